// SPDX-License-Identifier: Apache-2.0
// Reading YAML nodes into checked values: every error names file:line:col of the node.
#pragma once
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/range.hpp"
#include "core/types.hpp"
#include "core/units.hpp"

namespace shatter {

// Maps and lists nest at most this deep in a deck or a material file.
inline constexpr int kMaxYamlDepth = 64;

// Parses YAML `text` read from `file` (named in messages). A syntax error, nesting deeper than
// kMaxYamlDepth, a key that is not a single value, a duplicate key and aliases that expand to an
// unreasonable size are InputErrors at file:line:col; no yaml-cpp exception escapes.
YAML::Node loadYaml(const std::string& text, const std::string& file);
// As loadYaml, for the contents of file `path` (an unreadable file is an InputError).
YAML::Node loadYamlFile(const std::string& path);

// Reads checked values from the nodes of one file; every accessor refuses a node of the wrong
// kind (a single value where a map or list belongs, or the reverse) with a message at its place.
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  SourceLocation where(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const;

  // Rejects keys of a map that are not in `allowed`; requires `node` to be a map.
  void allowKeys(const YAML::Node& node, std::initializer_list<const char*> allowed,
                 const std::string& what) const;
  void allowKeys(const YAML::Node& node, const std::vector<const char*>& allowed,
                 const std::string& what) const;
  // The value of `key` in `map`; requires `map` to be a map and the key to be there.
  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const;
  // `node`, required to be a list.
  YAML::Node list(const YAML::Node& node, const std::string& what) const;

  std::string text(const YAML::Node& node, const std::string& what) const;
  // A quantity with units, as a scalar or as {value: ..., source: ...}.
  double quantity(const YAML::Node& node, const Dimension& dim, const std::string& what,
                  Range range = {}) const;
  double quantity(const YAML::Node& map, const char* key, const Dimension& dim, Range range,
                  double fallback) const;
  // A vector of `n` quantities, padded with zeros to three components.
  Vec3 vector(const YAML::Node& node, int n, const Dimension& dim, const std::string& what) const;
  bool boolean(const YAML::Node& node, const std::string& what) const;

 private:
  void requireMap(const YAML::Node& node, const std::string& what) const;

  std::string file_;
};

}  // namespace shatter
