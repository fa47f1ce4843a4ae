// The YAML tree the package's readers walk (libyaml underneath): what is null, what is a scalar,
// where each node starts, what a lookup of a missing key gives, and the limits a hostile file
// meets (nesting, aliases), each refusal at its line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/diagnostic.hpp"
#include "common/yaml_node.hpp"

namespace midas::yaml {
namespace {

std::string error_of(const std::string& text, int depth = 64) {
  try {
    parse(text, "f.yaml", depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlNode, NullIsThePlainWordsAndNothing) {
  Node n = parse("a: ~\nb: null\nc: NULL\nd:\ne: 'null'\nf: \"\"\ng: nil\n", "f.yaml", 64);
  for (const char* k : {"a", "b", "c", "d"}) EXPECT_TRUE(n[k].is_null()) << k;
  EXPECT_TRUE(n["e"].is_scalar());  // quoted: the word, not null
  EXPECT_EQ(n["e"].scalar(), "null");
  EXPECT_TRUE(n["f"].is_scalar());
  EXPECT_EQ(n["f"].scalar(), "");
  EXPECT_EQ(n["g"].scalar(), "nil");
  EXPECT_TRUE(parse("", "f.yaml", 64).is_null());
  EXPECT_TRUE(parse("# only a comment\n", "f.yaml", 64).is_null());
}

TEST(YamlNode, MarksAreWhereEachNodeStarts) {
  Node n = parse("speed: 0.2\narm:\n  poses: [rest, 'high']\n", "f.yaml", 64);
  EXPECT_EQ(n.mark().line, 0);
  EXPECT_EQ(n["speed"].mark().line, 0);
  EXPECT_EQ(n["speed"].mark().column, 7);
  const Node& poses = n["arm"]["poses"];
  ASSERT_TRUE(poses.is_sequence());
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_EQ(poses[0].mark().line, 2);
  EXPECT_EQ(poses[0].mark().column, 10);
  EXPECT_FALSE(poses[0].quoted());
  EXPECT_TRUE(poses[1].quoted());
  EXPECT_EQ(poses[1].scalar(), "high");
  EXPECT_EQ(poses[1].mark().column, 16);  // the quote
}

TEST(YamlNode, MissingKeysAndIndicesAreUndefinedNotErrors) {
  Node n = parse("a: [1, 2]\nb: text\n", "f.yaml", 64);
  EXPECT_FALSE(n["c"]);
  EXPECT_FALSE(n["c"]["d"]);          // deeper still
  EXPECT_FALSE(n["b"]["x"]);          // a scalar has no keys
  EXPECT_FALSE(n["a"][2]);            // out of range
  EXPECT_FALSE(n["a"]["x"]);          // a list has no keys
  EXPECT_FALSE(n[0]);                 // a mapping has no indices
  EXPECT_EQ(n["c"].mark().line, -1);
  EXPECT_EQ(n["c"].size(), 0u);
  EXPECT_TRUE(n["c"].items().empty());
  EXPECT_TRUE(n["c"].entries().empty());
}

TEST(YamlNode, AKeyGivenTwiceIsKeptForTheReaderToReport) {
  Node n = parse("a: 1\nb: 2\na: 3\n", "f.yaml", 64);
  ASSERT_EQ(n.entries().size(), 3u);
  EXPECT_EQ(n.entries()[2].first.scalar(), "a");
  EXPECT_EQ(n.entries()[2].first.mark().line, 2);
  EXPECT_EQ(n["a"].scalar(), "1");  // a lookup finds the first
}

TEST(YamlNode, AliasesAreTheAnchoredNodes) {
  Node n = parse("base: &b {speed: 0.2, radius: 0.35}\ncopy: *b\nlist: [&x one, *x]\n", "f.yaml", 64);
  EXPECT_EQ(n["copy"]["radius"].scalar(), "0.35");
  EXPECT_EQ(n["list"][1].scalar(), "one");
  EXPECT_EQ(error_of("a: *nowhere\n"), "f.yaml:1:4: error: YAML: alias '*nowhere' names no anchor before it");
}

TEST(YamlNode, AliasesThatWouldExplodeAreRefused) {
  // Nine levels of ten aliases each: a billion nodes from a few hundred bytes.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    std::string prev = "*l" + std::to_string(i - 1);
    text += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) text += (k ? ", " : "") + prev;
    text += "]\n";
  }
  std::string e = error_of(text);
  EXPECT_NE(e.find("error: YAML: aliases expand to more than"), std::string::npos) << e;
}

TEST(YamlNode, NestingDeeperThanTheLimitIsRefusedWhereItStarts) {
  EXPECT_EQ(error_of(std::string(40, '['), 32), "f.yaml:1:33: error: brackets nested more than 32 deep");
  std::string block;
  for (int i = 0; i < 10; ++i) block += std::string(2 * i, ' ') + "k:\n";
  block += std::string(20, ' ') + "v\n";
  EXPECT_EQ(error_of(block, 8), "f.yaml:9:17: error: lists and mappings nested more than 8 deep");
  EXPECT_EQ(error_of(block, 16), "");
}

TEST(YamlNode, SyntaxErrorsAtTheirPlaceEvenAtTheEndOfTheText) {
  EXPECT_EQ(error_of("a: [x\n"),
            "f.yaml:2:1: error: YAML: did not find expected ',' or ']' while parsing a flow sequence begun at line 1, column 4");
  // No final newline: the end is said on the last line, not on one after it.
  std::string e = error_of("a: [");
  EXPECT_EQ(e.rfind("f.yaml:1:5: error: YAML:", 0), 0u) << e;
  e = error_of("a: b\n\tc: d\n");
  EXPECT_EQ(e.rfind("f.yaml:2:1: error: YAML:", 0), 0u) << e;
  // Bytes that are no UTF-8: the reader's offset, turned into a line and column.
  e = error_of("a: b\nc: \xff\xfe\n");
  EXPECT_EQ(e.rfind("f.yaml:2:4: error: YAML:", 0), 0u) << e;
}

TEST(YamlNode, OnlyTheFirstDocument) {
  Node n = parse("a: 1\n---\nb: 2\n", "f.yaml", 64);
  EXPECT_EQ(n["a"].scalar(), "1");
  EXPECT_FALSE(n["b"]);
}

TEST(YamlNode, NumbersAsYamlWritesThem) {
  auto num = [](const std::string& text) { return parse("v: " + text + "\n", "f.yaml", 64)["v"].number(); };
  EXPECT_EQ(num("0.2"), 0.2);
  EXPECT_EQ(num("-3"), -3.0);
  EXPECT_EQ(num("+1.5e2"), 150.0);
  EXPECT_EQ(num(".5"), 0.5);
  EXPECT_TRUE(std::isinf(*num(".inf")));
  EXPECT_LT(*num("-.inf"), 0);
  EXPECT_TRUE(std::isnan(*num(".nan")));
  for (const char* bad : {"half", "1.2.3", "0x10", "inf", "nan", "1 m", "--1"}) EXPECT_FALSE(num(bad)) << bad;
  EXPECT_FALSE(parse("v: [1]\n", "f.yaml", 64)["v"].number());
  EXPECT_FALSE(parse("v:\n", "f.yaml", 64)["v"].number());
}

}  // namespace
}  // namespace midas::yaml
