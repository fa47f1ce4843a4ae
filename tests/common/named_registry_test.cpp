// The table behind an extension point: lookups, the messages and help it gives the command line,
// and the rows it refuses to hold.
#include <gtest/gtest.h>

#include "common/named_registry.hpp"

namespace {

struct Row {
  std::string name, help;
  int value = 0;
};
using Registry = midas::NamedRegistry<Row>;

TEST(NamedRegistry, FindsRowsByNameTheFirstBeingTheDefault) {
  Registry r("colour", {{"red", "the warm one", 1}, {"blue", "the cold one", 2}});
  EXPECT_EQ(r.default_entry().name, "red");
  EXPECT_EQ(r.at("blue").value, 2);
  EXPECT_EQ(r.find("green"), nullptr);
  EXPECT_EQ(r.names(), (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(r.name_list(), "red, blue");
  EXPECT_EQ(r.help("blue"), "red: the warm one; blue (default): the cold one");
  EXPECT_EQ(r.help(""), "red: the warm one; blue: the cold one");
}

TEST(NamedRegistry, AnUnknownNameIsRefusedListingTheKnownOnes) {
  Registry r("colour", {{"red", "the warm one"}, {"blue", "the cold one"}});
  EXPECT_EQ(r.unknown("green"), "unknown colour 'green'; known: red, blue");
  EXPECT_THROW(
      {
        try {
          r.at("green");
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "unknown colour 'green'; known: red, blue");
          throw;
        }
      },
      std::invalid_argument);
}

TEST(NamedRegistry, RefusesNoRowsADuplicateAndARowWithoutHelp) {
  EXPECT_THROW(Registry("colour", {}), std::logic_error);
  EXPECT_THROW(Registry("colour", {{"red", "warm"}, {"red", "again"}}), std::logic_error);
  EXPECT_THROW(Registry("colour", {{"red", ""}}), std::logic_error);
  EXPECT_THROW(Registry("colour", {{"", "nameless"}}), std::logic_error);
}

}  // namespace
