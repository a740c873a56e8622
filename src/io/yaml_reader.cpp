// SPDX-License-Identifier: Apache-2.0
#include "io/yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>

#include <fstream>
#include <map>
#include <sstream>

namespace shatter {

namespace {

// Upper bound on the nodes visited when checking a file: an alias counts each time it is used,
// so a few nested aliases cannot make the check (or a later Dump) take for ever.
constexpr long kMaxYamlNodes = 1000000;

SourceLocation locationOf(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

// "a single value 'linear'", "a list", "a map", "nothing": what a node is, for messages.
std::string kindOf(const YAML::Node& node) {
  if (node.IsScalar()) {
    const std::string& t = node.Scalar();
    return "a single value '" + (t.size() > 40 ? t.substr(0, 40) + "..." : t) + "'";
  }
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

// Walks the tree below `node`, refusing deep nesting, keys that are not single values and
// duplicate keys (yaml-cpp keeps both and lookups see only the first).
void checkTree(const YAML::Node& node, const std::string& file, int depth, long& visited) {
  if (++visited > kMaxYamlNodes)
    throw InputError("the YAML expands to more than " + std::to_string(kMaxYamlNodes) +
                         " nodes (aliases used too often?)",
                     locationOf(file, node.Mark()));
  if (!node.IsMap() && !node.IsSequence()) return;
  if (depth > kMaxYamlDepth)
    throw InputError(
        "maps and lists nested deeper than " + std::to_string(kMaxYamlDepth) + " levels",
        locationOf(file, node.Mark()));
  if (node.IsSequence()) {
    for (const auto& item : node) checkTree(item, file, depth + 1, visited);
    return;
  }
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw InputError("a key must be a single name, not " + kindOf(kv.first),
                       locationOf(file, kv.first.Mark()));
    const auto [it, inserted] = seen.emplace(kv.first.Scalar(), kv.first.Mark());
    if (!inserted)
      throw InputError("duplicate key '" + kv.first.Scalar() + "' (first given at line " +
                           std::to_string(it->second.line + 1) + ")",
                       locationOf(file, kv.first.Mark()));
    checkTree(kv.second, file, depth + 1, visited);
  }
}

}  // namespace

YAML::Node loadYaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(
        "maps and lists nested deeper than " + std::to_string(kMaxYamlDepth) + " levels",
        locationOf(file, e.mark));
  } catch (const YAML::Exception& e) {
    throw InputError("YAML syntax: " + e.msg, locationOf(file, e.mark));
  }
  long visited = 0;
  checkTree(root, file, 0, visited);
  return root;
}

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return loadYaml(text.str(), path);
}

SourceLocation YamlReader::where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void YamlReader::fail(const YAML::Node& node, const std::string& message) const {
  throw InputError(message, where(node));
}

void YamlReader::allowKeys(const YAML::Node& node, std::initializer_list<const char*> allowed,
                           const std::string& what) const {
  allowKeys(node, std::vector<const char*>(allowed), what);
}

void YamlReader::allowKeys(const YAML::Node& node, const std::vector<const char*>& allowed,
                           const std::string& what) const {
  requireMap(node, what);
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (ok) continue;
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    fail(kv.first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
  }
}

YAML::Node YamlReader::require(const YAML::Node& map, const char* key,
                               const std::string& what) const {
  requireMap(map, what);
  const YAML::Node n = map[key];
  if (!n) fail(map, what + " needs '" + key + "'");
  return n;
}

YAML::Node YamlReader::list(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + " must be a list such as [a, b], not " + kindOf(node));
  return node;
}

void YamlReader::requireMap(const YAML::Node& node, const std::string& what) const {
  if (node.IsMap()) return;
  std::string example;
  // The model blocks are the ones written as one word most often ("eos: linear").
  if (node.IsScalar() && node.Scalar().size() <= 40 &&
      (what == "eos" || what == "strength" || what == "failure"))
    example = " such as {type: " + node.Scalar() + ", ...}";
  fail(node, what + " must be a map of keys" + example + ", not " + kindOf(node));
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a single value, not " + kindOf(node));
  return node.Scalar();
}

double YamlReader::quantity(const YAML::Node& node, const Dimension& d, const std::string& what,
                            Range range) const {
  YAML::Node valueNode = node;
  if (node.IsMap()) {
    allowKeys(node, {"value", "source"}, what);
    valueNode = require(node, "value", what);
  }
  if (!valueNode.IsScalar()) fail(valueNode, what + " must be a number with units");
  double v = 0;
  try {
    v = parseAs(valueNode.Scalar(), d);
  } catch (const UnitError& e) {
    SourceLocation loc = where(valueNode);
    // A plain scalar starts at its mark; quoted ones have one leading quote character.
    const YAML::Mark m = valueNode.Mark();
    const int quote = valueNode.Tag() == "!" ? 1 : 0;
    if (!m.is_null()) loc.column = m.column + 1 + quote + e.column;
    throw InputError(what + ": " + e.what(), loc);
  }
  if (!range.contains(v)) {
    std::ostringstream s;
    s << what << " = " << valueNode.Scalar() << " is out of range: allowed " << range.str()
      << " (SI units, " << d.str() << ")";
    fail(valueNode, s.str());
  }
  return v;
}

double YamlReader::quantity(const YAML::Node& map, const char* key, const Dimension& d, Range range,
                            double fallback) const {
  requireMap(map, std::string("the block holding '") + key + "'");
  const YAML::Node n = map[key];
  return n ? quantity(n, d, key, range) : fallback;
}

Vec3 YamlReader::vector(const YAML::Node& node, int n, const Dimension& d,
                        const std::string& what) const {
  if (!node.IsSequence() || static_cast<int>(node.size()) != n)
    fail(node, what + " must be a list of " + std::to_string(n) + " values (one per dimension)");
  Vec3 out = Vec3::Zero();
  for (int k = 0; k < n; ++k) out[k] = quantity(node[k], d, what);
  return out;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  const std::string t = text(node, what);
  if (t == "true" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "no" || t == "off") return false;
  fail(node, what + " must be true or false, got '" + t + "'");
}

}  // namespace shatter
