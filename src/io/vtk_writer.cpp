// SPDX-License-Identifier: Apache-2.0
#include "io/vtk_writer.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>

#include "io/output_file.hpp"

namespace shatter {

namespace {

struct Array {
  std::string name, type;
  int components;
  std::vector<char> bytes;
};

template <class T>
Array makeArray(const std::string& name, const char* type, int components,
                const std::vector<T>& v) {
  Array a{name, type, components, {}};
  a.bytes.resize(v.size() * sizeof(T));
  if (!v.empty()) std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

const FieldView* findField(const std::vector<FieldView>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

// Cells a piece writes: its own, or one vertex per point for a particle piece.
template <int Dim>
std::size_t cellCount(const FramePiece<Dim>& piece) {
  return piece.cells.size() > 0 ? piece.cells.size() : piece.points.count;
}

// One written array of field `name` over the points (onCells false) or cells of every piece; a
// piece without the field (or with it on the other kind) writes zeros.
template <int Dim>
bool gatherField(const std::vector<FramePiece<Dim>>& pieces, const std::string& name, bool onCells,
                 std::vector<Array>& out) {
  const FieldView* first = nullptr;
  std::size_t total = 0;
  for (const auto& piece : pieces) {
    const FieldView* f = findField(piece.fields, name);
    if (f && f->onCells == onCells && !first) first = f;
    total += onCells ? cellCount(piece) : piece.points.count;
  }
  if (!first) return false;
  const int nc = first->components;
  std::vector<float> v(nc * total, 0.0f);
  std::size_t base = 0;
  for (const auto& piece : pieces) {
    const std::size_t n = onCells ? cellCount(piece) : piece.points.count;
    const FieldView* f = findField(piece.fields, name);
    // A particle piece's vertex cell i is its point i: beside a mesh's cell field (a run of two
    // solvers) the particles' point field fills their cells.
    const bool vertices = onCells && piece.cells.size() == 0;
    if (f && (f->onCells == onCells || vertices))
      for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < nc; ++c) v[nc * (base + i) + c] = static_cast<float>((*f)(i, c));
    base += n;
  }
  out.push_back(makeArray(first->arrayName(), "Float32", nc, v));
  return true;
}

}  // namespace

template <int Dim>
void writeVtu(const std::string& path, const std::vector<FramePiece<Dim>>& pieces,
              const std::vector<std::string>& fields) {
  std::size_t nPoints = 0;
  for (const auto& piece : pieces) nPoints += piece.points.count;
  std::vector<float> xyz(3 * nPoints, 0.0f);
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  std::size_t base = 0;
  for (const auto& piece : pieces) {
    const auto& pv = piece.points;
    for (std::size_t i = 0; i < pv.count; ++i)
      for (int d = 0; d < Dim; ++d) xyz[3 * (base + i) + d] = static_cast<float>(pv.x(i, d));
    if (piece.cells.size() == 0) {  // particles: one vertex cell each
      for (std::size_t i = 0; i < pv.count; ++i)
        conn.push_back(static_cast<std::int64_t>(base + i)),
            offsets.push_back(static_cast<std::int64_t>(conn.size())), types.push_back(1);
    } else {
      const std::int64_t start = static_cast<std::int64_t>(conn.size());
      for (const auto c : piece.cells.connectivity)
        conn.push_back(c + static_cast<std::int64_t>(base));
      for (const auto o : piece.cells.offsets) offsets.push_back(o + start);
      types.insert(types.end(), piece.cells.types.begin(), piece.cells.types.end());
    }
    base += pv.count;
  }
  std::vector<Array> pointData, cellData;
  for (const auto& name : fields) {
    gatherField(pieces, name, false, pointData);
    gatherField(pieces, name, true, cellData);
  }
  std::vector<Array> all = {makeArray("Points", "Float32", 3, xyz)};
  all.insert(all.end(), pointData.begin(), pointData.end());
  all.insert(all.end(), cellData.begin(), cellData.end());
  all.push_back(makeArray("connectivity", "Int64", 1, conn));
  all.push_back(makeArray("offsets", "Int64", 1, offsets));
  all.push_back(makeArray("types", "UInt8", 1, types));

  std::ostringstream xml;
  std::vector<std::uint64_t> offs;
  std::uint64_t off = 0;
  for (const auto& a : all) offs.push_back(off), off += sizeof(std::uint64_t) + a.bytes.size();
  auto da = [&](std::size_t k) {
    xml << "<DataArray type=\"" << all[k].type << "\" Name=\"" << all[k].name
        << "\" NumberOfComponents=\"" << all[k].components << "\" format=\"appended\" offset=\""
        << offs[k] << "\"/>\n";
  };
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
      << "<Piece NumberOfPoints=\"" << nPoints << "\" NumberOfCells=\"" << types.size()
      << "\">\n<Points>\n";
  da(0);
  xml << "</Points>\n<PointData>\n";
  std::size_t k = 1;
  for (; k <= pointData.size(); ++k) da(k);
  xml << "</PointData>\n";
  if (!cellData.empty()) {
    xml << "<CellData>\n";
    for (; k <= pointData.size() + cellData.size(); ++k) da(k);
    xml << "</CellData>\n";
  }
  xml << "<Cells>\n";
  for (; k < all.size(); ++k) da(k);
  xml << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";

  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        out << xml.str();
        for (const auto& a : all) {
          const std::uint64_t len = a.bytes.size();
          out.write(reinterpret_cast<const char*>(&len), sizeof len);
          out.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
        }
        out << "\n</AppendedData>\n</VTKFile>\n";
      },
      true);
}

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
           "<Collection>\n";
    out.precision(10);
    for (const auto& [t, file] : frames)
      out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
  });
}

template void writeVtu<1>(const std::string&, const std::vector<FramePiece<1>>&,
                          const std::vector<std::string>&);
template void writeVtu<2>(const std::string&, const std::vector<FramePiece<2>>&,
                          const std::vector<std::string>&);
template void writeVtu<3>(const std::string&, const std::vector<FramePiece<3>>&,
                          const std::vector<std::string>&);

}  // namespace shatter
