// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <string>

#include "io/yaml_reader.hpp"

using namespace shatter;

namespace {

// The message of the InputError thrown by loadYaml(text), or "" when none is thrown.
std::string loadError(const std::string& text) {
  try {
    loadYaml(text, "deck.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// "a: [[...[1]...]]" with `depth` nested lists.
std::string nestedLists(int depth) {
  std::string text = "a: ";
  text.append(depth, '[').append("1").append(depth, ']').append("\n");
  return text;
}

}  // namespace

TEST(LoadYaml, DuplicateKeysAreRefusedAtTheSecondOne) {
  const std::string m = loadError("a: 1\nb:\n  c: 2\n  c: 3\n");
  EXPECT_TRUE(has(m, "deck.yaml:4:3: duplicate key 'c' (first given at line 3)")) << m;
  EXPECT_TRUE(has(loadError("l: [{x: 1, x: 2}]\n"), "duplicate key 'x'"));
  EXPECT_EQ(loadError("a: {c: 1}\nb: {c: 2}\n"), "");  // the same key in two maps is fine
}

TEST(LoadYaml, KeysAreSingleNames) {
  EXPECT_TRUE(has(loadError("[a, b]: 1\n"), "deck.yaml:1:1: a key must be a single name"));
  EXPECT_TRUE(has(loadError("{a: 1}: 2\n"), "a key must be a single name"));
}

TEST(LoadYaml, DeepNestingIsAShatterError) {
  const std::string m = loadError(nestedLists(50000));
  EXPECT_TRUE(has(m, "nested deeper than 64 levels")) << m;
  EXPECT_FALSE(has(m, "bad file")) << m;
  EXPECT_EQ(loadError(nestedLists(64)), "");
  EXPECT_TRUE(
      has(loadError(nestedLists(65)), "deck.yaml:1:68: maps and lists nested deeper than 64"));
}

// Nine levels of ten aliases each expand to 10^9 nodes.
TEST(LoadYaml, AliasesCannotExpandWithoutBound) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string name = std::to_string(level), previous = std::to_string(level - 1);
    text.append("a").append(name).append(": &a").append(name).append(" [");
    for (int k = 0; k < 10; ++k) text.append(k ? ", *a" : "*a").append(previous);
    text.append("]\n");
  }
  EXPECT_TRUE(has(loadError(text), "expands to more than"));
}

TEST(LoadYaml, SyntaxErrorsNameTheirPlace) {
  EXPECT_TRUE(has(loadError("a: [1, 2\n"), "deck.yaml:"));
  EXPECT_TRUE(has(loadError("a: [1, 2\n"), "YAML syntax"));
}

// A single value where a map or a list belongs (and the reverse) is a message at its place,
// never yaml-cpp's "operator[] call on a scalar" or "bad conversion".
TEST(YamlReader, NodesOfTheWrongKindAreRefusedWhereTheyAre) {
  const YAML::Node root = loadYaml("eos: linear\nfields: stress\nname: [a]\n", "deck.yaml");
  const YamlReader r("deck.yaml");
  auto message = [](auto&& read) {
    try {
      read();
    } catch (const InputError& e) {
      return std::string(e.what());
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return std::string();
  };
  const std::string eos = message([&] { r.require(root["eos"], "type", "eos"); });
  EXPECT_TRUE(has(eos, "deck.yaml:1:6: eos must be a map of keys such as {type: linear, ...}"))
      << eos;
  const std::string fields = message([&] { r.list(root["fields"], "fields"); });
  EXPECT_TRUE(has(fields, "deck.yaml:2:9: fields must be a list")) << fields;
  const std::string name = message([&] { r.text(root["name"], "name"); });
  EXPECT_TRUE(has(name, "deck.yaml:3:7: name must be a single value")) << name;
  const std::string table =
      message([&] { r.quantity(root["eos"], "bulk_modulus", dim::pressure, {}, 0.0); });
  EXPECT_TRUE(has(table, "deck.yaml:1:6:")) << table;
  EXPECT_FALSE(has(table, "not an InputError")) << table;
}

TEST(InputError, MessagesDoNotEchoLongInputWhole) {
  std::string name;
  for (int k = 0; k < 500; ++k) name += "\xc3\xa9";  // é, two bytes in UTF-8
  const YAML::Node root = loadYaml("{" + name + ": 1}\n", "deck.yaml");
  const YamlReader r("deck.yaml");
  try {
    r.allowKeys(root, {"problem"}, "the deck");
    ADD_FAILURE() << "an unknown key was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_LT(m.size(), 300u) << m;
    EXPECT_TRUE(has(m, "deck.yaml:1:2: unknown key '")) << m;
    EXPECT_TRUE(has(m, "...(502 characters) in the deck (allowed: problem)")) << m;
  }
  std::string words;
  for (int k = 0; k < 2000; ++k) words += "a ";
  const std::string m = InputError("unknown body '" + words + "' (known: target)").what();
  EXPECT_LE(m.size(), 620u);
  EXPECT_TRUE(has(m, "unknown body 'a a")) << m;
  EXPECT_TRUE(has(m, " [...] ")) << m;
  EXPECT_TRUE(has(m, "' (known: target)")) << m;
  const std::string ordinary(500, 'x');
  EXPECT_EQ(InputError(ordinary).what(), ordinary);
}
