// The JSON views: goal choices from the suggestions, the world, the embedded assets.
#include <gtest/gtest.h>

#include "mission_double.hpp"
#include "server/assets.hpp"
#include "server/views.hpp"

namespace {

using namespace midas::server;

TEST(GoalChoices, ItemPlaceAndLabelComeFromTheWorldsNames) {
  const auto world = doubles::double_world();
  auto choices = goal_choices({"bring migralgine to the person", "put water in table", "hand water over to Sam",
                               "go to the kitchen", "dance"},
                              world);
  ASSERT_EQ(choices.size(), 5u);
  EXPECT_EQ(choices[0].item, "migralgine");
  EXPECT_EQ(choices[0].place_kind, "person");
  EXPECT_EQ(choices[0].label, "Bring it to me");
  EXPECT_EQ(choices[1].item, "water");
  EXPECT_EQ(choices[1].place, "table");
  EXPECT_EQ(choices[1].place_kind, "scene");
  EXPECT_EQ(choices[1].label, "Put it in the table");
  EXPECT_EQ(choices[2].place_kind, "person");
  EXPECT_EQ(choices[3].item, "");
  EXPECT_EQ(choices[3].place, "kitchen");
  EXPECT_EQ(choices[3].place_kind, "room");
  EXPECT_EQ(choices[4].place_kind, "");
  EXPECT_EQ(choices[4].label, "Dance");
}

TEST(WorldView, MapRowsTopFirstAndItemsWithLabels) {
  const auto world = doubles::double_world();
  auto w = world_json(world);
  EXPECT_EQ(w["map"]["rows"][0], std::string(100, '1'));
  EXPECT_EQ(w["map"]["rows"][30].get<std::string>()[50], '0');  // the doorway
  EXPECT_EQ(w["map"]["rows"][10].get<std::string>()[50], '1');  // the wall
  EXPECT_EQ(w["items"][0]["label"], "migraine tablets");
  EXPECT_EQ(w["person"]["waypoint"], "pt5");
  EXPECT_EQ(w["doors"][0]["rooms"][1], "kitchen");
}

TEST(Assets, ThePageIsEmbeddedWithContentTypes) {
  const Asset* index = find_asset("/");
  ASSERT_NE(index, nullptr);
  EXPECT_EQ(index->path, "/index.html");
  EXPECT_EQ(index->content_type, "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("<html"), std::string_view::npos);
  ASSERT_NE(find_asset("/app.js"), nullptr);
  ASSERT_NE(find_asset("/style.css"), nullptr);
  EXPECT_EQ(find_asset("/../index.html"), nullptr);
  EXPECT_EQ(find_asset("index.html"), nullptr);
}

}  // namespace
