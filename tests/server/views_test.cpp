// The JSON views: goal choices from the suggestions, the world, the embedded assets.
#include <gtest/gtest.h>

#include <cmath>

#include "mission_double.hpp"
#include "plan/plan_io.hpp"
#include "server/assets.hpp"
#include "server/live_mission.hpp"
#include "server/views.hpp"
#include "translate/translator.hpp"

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

// The page draws an item where it lies on the floor plan, as the world file says (its `at`, else
// its approach pose's xyz, from its waypoint), and during a run where the simulation has it.
TEST(WorldView, ItemsCarryWhereTheyLie) {
  auto world = doubles::double_world();
  world.items[0].approach.xyz = {0.6, 0.1, 0.5};  // ahead of pt2 (facing +y) and to its left
  world.items[1].at = midas::world::Point3{1.0, 0.0, 0.8};
  auto w = world_json(world);
  const double theta = 1.57;
  EXPECT_NEAR(w["items"][0]["x"].get<double>(), 2 + 0.6 * std::cos(theta) - 0.1 * std::sin(theta), 1e-9);
  EXPECT_NEAR(w["items"][0]["y"].get<double>(), 4.5 + 0.6 * std::sin(theta) + 0.1 * std::cos(theta), 1e-9);
  EXPECT_NEAR(w["items"][1]["x"].get<double>(), 7.0, 1e-9);  // pt4 at (6, 3) facing +x
  EXPECT_NEAR(w["items"][1]["y"].get<double>(), 3.0, 1e-9);

  WorldSnapshot snap;
  snap.items.push_back({"migralgine", "scene", "table", "pt2", midas::world::Point2{1.5, 4.0}, false});
  snap.items.push_back({"water", "held", "", "", std::nullopt, false});
  auto live = snapshot_json(snap, 3.0);
  EXPECT_EQ(live["items"][0]["x"], 1.5);
  EXPECT_EQ(live["items"][0]["y"], 4.0);
  EXPECT_FALSE(live["items"][1].contains("x"));  // held: the page draws it with the robot
}

// A plan that repeats an action: the page lights the step the server names, not the first row
// whose action looks the same. The step map of the translation is what says which step a state is.
TEST(LiveView, StateEventsNameTheirPlanStep) {
  using namespace midas;
  const auto world = doubles::double_world();
  const std::string lib_text = R"(domain: d
operators:
  go:
    parameters: ?to
    note: go to ?to
    on_entry:
      - Go(To=?to)
    completion_event: Arrived
  look:
    stages:
      - on_entry:
          - Look()
        completion_event: Seen
      - name: again
        on_entry:
          - Look()
        completion_event: Seen
)";
  supervisor::MissionPlan mp;
  mp.plan = plan::read_plan("(go pt2)\n(look)\n(go pt2)\n", "p.txt");
  translate::Translation t = translate::translate_plan(mp.plan, translate::read_handler_library(lib_text, "l.yaml"), "p.txt");
  mp.scenario = t.scenario;
  mp.steps = t.steps;
  LiveMission live(world);
  live.begin("go twice");
  live.planned(mp);
  live.state_entered("go pt2", "go to pt2", std::chrono::seconds(1));
  EXPECT_EQ(live.status()["step"], 0);
  live.state_entered("look", "", std::chrono::seconds(2));
  EXPECT_EQ(live.status()["step"], 1);
  live.state_entered("look [again]", "", std::chrono::seconds(2));
  EXPECT_EQ(live.status()["step"], 1);  // a later stage is its step's
  live.state_entered("go pt2 #2", "go to pt2", std::chrono::seconds(3));
  EXPECT_EQ(live.status()["step"], 2);  // not 0, though the action is the same
  EXPECT_EQ(live.status()["steps_entered"], nlohmann::json({0, 1, 2}));
  live.state_entered("PlanCompleted", "", std::chrono::seconds(4));
  EXPECT_TRUE(live.status()["step"].is_null());
  // The plan's rows carry the state that starts each step.
  auto rows = plan_json(mp, world, nullptr)["steps"];
  EXPECT_EQ(rows[0]["state"], "go pt2");
  EXPECT_EQ(rows[2]["state"], "go pt2 #2");
  EXPECT_EQ(rows[2]["index"], 2);
  // A replan starts the table afresh.
  live.planned(mp);
  EXPECT_EQ(live.status()["steps_entered"], nlohmann::json::array());
}

// What the person reads while the robot plans and replans: the request in words, the reason.
TEST(LiveView, PlanningAndReplansAreToldInWords) {
  using namespace midas;
  const auto world = doubles::double_world();
  LiveMission live(world);
  live.begin("bring w7-thing to the person");
  EXPECT_EQ(live.status()["doing"], "Planning.");  // not the request's PDDL names
  live.accepted("Bring the keys to me");
  EXPECT_EQ(live.status()["doing"], "Planning: Bring the keys to me.");
  supervisor::MissionPlan first;
  first.plan = plan::read_plan("(go pt2)\n", "p.txt");
  live.planned(first);
  supervisor::MissionPlan second = first;
  second.told = "The front door is closed; I am going through the garden";
  live.replanned("the front-door is closed", 1, second);
  EXPECT_EQ(live.status()["doing"], second.told);
  EXPECT_EQ(live.status()["told"], second.told);  // kept in view while the new plan runs
  nlohmann::json plans = live.plans()["plans"];
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[0]["attempt"], 0);
  EXPECT_EQ(plans[0]["reason"], "");
  EXPECT_EQ(plans[1]["attempt"], 1);
  EXPECT_EQ(plans[1]["reason"], "the front-door is closed");
  EXPECT_EQ(plans[1]["told"], second.told);
  EXPECT_EQ(plans[1]["plan"]["steps"].size(), 1u);
  live.begin("again");
  EXPECT_EQ(live.plans()["plans"].size(), 0u);  // a new mission, a new history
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
