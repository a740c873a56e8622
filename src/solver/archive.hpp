// SPDX-License-Identifier: Apache-2.0
// Checkpoint state as named datasets. A solver saves each of its arrays under a name
// (`sph/x`, `sph/state`) as a table of `count` rows of `components` numbers of one type; the
// run saves its clock and histories the same way. The file format behind it (HDF5) lives in
// io/checkpoint; solvers see only these two interfaces.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace shatter {

enum class ScalarType : std::uint8_t { Float64, Int32, Int64, UInt8 };

template <class T>
constexpr ScalarType scalarTypeOf() {
  if constexpr (std::is_same_v<T, double>)
    return ScalarType::Float64;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return ScalarType::Int32;
  else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, long>)
    return ScalarType::Int64;
  else {
    static_assert(std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::int8_t>,
                  "datasets hold double, int32, int64 or bytes");
    return ScalarType::UInt8;
  }
}

// The scalar an item of type Item is made of, and how many it holds: a double, an Eigen vector
// or matrix of doubles, or a struct of doubles such as PointState.
template <class Item>
struct ItemLayout {
  using Scalar = std::conditional_t<std::is_integral_v<Item>, Item, double>;
  static constexpr std::size_t components = sizeof(Item) / sizeof(Scalar);
  static_assert(sizeof(Item) % sizeof(Scalar) == 0, "an item is a whole number of scalars");
};

class ArchiveWriter {
 public:
  virtual ~ArchiveWriter() = default;
  // Writes rows x components scalars of `type` from `data` under `name`.
  virtual void write(const std::string& name, ScalarType type, std::size_t rows,
                     std::size_t components, const void* data) = 0;

  // The first `rows` items of a vector (all by default).
  template <class Item>
  void put(const std::string& name, const std::vector<Item>& v, std::size_t rows = SIZE_MAX) {
    using L = ItemLayout<Item>;
    write(name, scalarTypeOf<typename L::Scalar>(), rows == SIZE_MAX ? v.size() : rows,
          L::components, v.data());
  }
  template <class T>
  void putScalar(const std::string& name, T value) {
    write(name, scalarTypeOf<T>(), 1, 1, &value);
  }
  void putText(const std::string& name, const std::string& s) {
    write(name, ScalarType::UInt8, s.size(), 1, s.data());
  }
};

class ArchiveReader {
 public:
  virtual ~ArchiveReader() = default;
  // Rows of dataset `name`, checked to hold `components` scalars of `type` per row; throws
  // InputError naming the dataset and the file when it is missing or has another shape.
  virtual std::size_t rows(const std::string& name, ScalarType type,
                           std::size_t components) const = 0;
  // Reads the whole dataset into `data` (rows(...) x components scalars).
  virtual void read(const std::string& name, ScalarType type, std::size_t components,
                    void* data) const = 0;
  virtual bool has(const std::string& name) const = 0;
  // Throws InputError naming the archive: for saved state that is inconsistent or out of range.
  [[noreturn]] virtual void refuse(const std::string& reason) const = 0;

  template <class Item>
  void get(const std::string& name, std::vector<Item>& v) const {
    using L = ItemLayout<Item>;
    const auto type = scalarTypeOf<typename L::Scalar>();
    v.resize(rows(name, type, L::components));
    if (!v.empty()) read(name, type, L::components, v.data());
  }
  template <class T>
  T getScalar(const std::string& name) const {
    std::vector<T> v;
    get(name, v);
    if (v.size() != 1) refuse("dataset '" + name + "' is not a single value");
    return v[0];
  }
  std::string getText(const std::string& name) const {
    std::vector<std::uint8_t> bytes;
    get(name, bytes);
    return std::string(bytes.begin(), bytes.end());
  }
};

}  // namespace shatter
