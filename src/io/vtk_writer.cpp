#include "io/vtk_writer.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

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
  std::memcpy(a.bytes.data(), v.data(), a.bytes.size());
  return a;
}

}  // namespace

template <int Dim>
void writeVtu(const std::string& path, const sph::Particles<Dim>& p,
              const std::vector<std::string>& fields) {
  const std::size_t n = p.nReal;
  std::vector<float> xyz(3 * n, 0.0f);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) xyz[3 * i + d] = static_cast<float>(p.x[i][d]);
  std::vector<Array> pointData;
  auto scalar = [&](const std::string& name, auto get) {
    std::vector<float> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<float>(get(i));
    pointData.push_back(makeArray(name, "Float32", 1, v));
  };
  for (const auto& f : fields) {
    if (f == "velocity") {
      std::vector<float> v(3 * n, 0.0f);
      for (std::size_t i = 0; i < n; ++i)
        for (int d = 0; d < Dim; ++d) v[3 * i + d] = static_cast<float>(p.v[i][d]);
      pointData.push_back(makeArray("velocity_m_per_s", "Float32", 3, v));
    } else if (f == "pressure") {
      scalar("pressure_Pa", [&](std::size_t i) { return p.state[i].p; });
    } else if (f == "density") {
      scalar("density_kg_per_m3", [&](std::size_t i) { return p.rho[i]; });
    } else if (f == "damage") {
      scalar("damage", [&](std::size_t i) { return p.state[i].damage; });
    } else if (f == "plastic_strain") {
      scalar("plastic_strain", [&](std::size_t i) { return p.state[i].eps_p; });
    } else if (f == "internal_energy") {
      scalar("internal_energy_J_per_kg", [&](std::size_t i) { return p.state[i].e; });
    } else if (f == "body") {
      scalar("body", [&](std::size_t i) { return p.body[i]; });
    } else if (f == "stress") {
      std::vector<float> v(9 * n);
      for (std::size_t i = 0; i < n; ++i) {
        const Mat3 s = p.state[i].sigma();
        for (int k = 0; k < 9; ++k) v[9 * i + k] = static_cast<float>(s(k / 3, k % 3));
      }
      pointData.push_back(makeArray("stress_Pa", "Float32", 9, v));
    }
  }
  std::vector<std::int64_t> conn(n), offsets(n);
  std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  for (std::size_t i = 0; i < n; ++i) conn[i] = i, offsets[i] = i + 1;
  std::vector<Array> all = {makeArray("Points", "Float32", 3, xyz)};
  all.insert(all.end(), pointData.begin(), pointData.end());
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
      << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n<Points>\n";
  da(0);
  xml << "</Points>\n<PointData>\n";
  for (std::size_t k = 1; k <= pointData.size(); ++k) da(k);
  xml << "</PointData>\n<Cells>\n";
  for (std::size_t k = pointData.size() + 1; k < all.size(); ++k) da(k);
  xml << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";

  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << xml.str();
  for (const auto& a : all) {
    const std::uint64_t len = a.bytes.size();
    out.write(reinterpret_cast<const char*>(&len), sizeof len);
    out.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
  }
  out << "\n</AppendedData>\n</VTKFile>\n";
}

void writePvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  out.precision(10);
  for (const auto& [t, file] : frames)
    out << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
  out << "</Collection>\n</VTKFile>\n";
}

template void writeVtu<1>(const std::string&, const sph::Particles<1>&,
                          const std::vector<std::string>&);
template void writeVtu<2>(const std::string&, const sph::Particles<2>&,
                          const std::vector<std::string>&);
template void writeVtu<3>(const std::string&, const sph::Particles<3>&,
                          const std::vector<std::string>&);

}  // namespace shatter
