// Init-state extraction: the problem of a small world against one written by hand, the path
// graph with doors open and closed, goals read from requests, and plans found for the example.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "common/files.hpp"
#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "world/extract.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

const std::string kSource = MIDAS_SOURCE_DIR;

const pddl::Domain& sam() {
  static const pddl::Domain d = pddl::parse_domain(read_file(kSource + "/examples/sam/domain.pddl"), "domain.pddl");
  return d;
}

const World& small() {
  static const World w = load_world(kSource + "/tests/data/world/small/world.yaml");
  return w;
}

const World& apartment() {
  static const World w = load_world(kSource + "/examples/sam/world.yaml");
  return w;
}

// A problem as sets of strings, so that two texts that say the same compare equal.
struct Facts {
  std::string name;
  std::set<std::string> objects, init, values, goal;
  bool metric = false;
};

Facts facts_of(const std::string& text, const std::string& file) {
  const pddl::Domain& d = sam();
  pddl::Problem p = pddl::parse_problem(d, text, file);
  EXPECT_TRUE(p.warnings.empty()) << file << ": " << (p.warnings.empty() ? "" : p.warnings[0].message);
  Facts f;
  f.name = p.name;
  for (const auto& o : p.objects) f.objects.insert(o.name + " - " + d.types[o.types.at(0)].name);
  for (const auto& a : p.init) f.init.insert(pddl::to_string(d, p, a));
  for (const auto& [fv, v] : p.function_values) {
    std::string s = "(" + d.functions[fv.function].name;
    for (int o : fv.args) s += " " + p.objects[o].name;
    f.values.insert(s + ") = " + std::to_string(v));
  }
  for (const auto& l : p.goal) f.goal.insert((l.negated ? "not " : "") + pddl::to_string(d, p, l.atom));
  f.metric = p.minimize_total_cost;
  return f;
}

planner::PlannerResult plan(const std::string& problem_text) {
  pddl::Problem p = pddl::parse_problem(sam(), problem_text, "extracted.pddl");
  return planner::solve(sam(), p, planner::PlannerOptions{});
}

// The moves of a plan as "a>b" strings.
std::vector<std::string> moves(const planner::PlannerResult& r) {
  std::vector<std::string> out;
  for (const auto& s : r.plan.steps)
    if (s.action == "move-mobile-base" || s.action == "move-through-door") out.push_back(s.args.at(0) + ">" + s.args.at(1));
  return out;
}

bool has_path(const Connectivity& c, const std::string& a, const std::string& b) {
  return std::any_of(c.paths.begin(), c.paths.end(), [&](const Connection& p) { return p.from == a && p.to == b; });
}
const Connection* path(const Connectivity& c, const std::string& a, const std::string& b) {
  for (const auto& p : c.paths)
    if (p.from == a && p.to == b) return &p;
  return nullptr;
}

TEST(Extract, SmallWorldMatchesTheHandWrittenProblem) {
  std::string text = extract_problem(small(), "bring migralgine to the person");
  Facts got = facts_of(text, "extracted.pddl");
  Facts want = facts_of(read_file(kSource + "/tests/data/world/small/expected-bring.pddl"), "expected-bring.pddl");
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.objects, want.objects);
  EXPECT_EQ(got.init, want.init);
  EXPECT_EQ(got.values, want.values);
  EXPECT_EQ(got.goal, want.goal);
  EXPECT_TRUE(got.metric);
  // The same world and request give the same text, byte for byte.
  EXPECT_EQ(text, extract_problem(small(), "bring migralgine to the person"));
}

TEST(Extract, AnItemInTheClampAtTheStart) {
  World w = small();
  w.robot.holding = "cup";
  w.items[1].waypoint.clear();
  std::string text = extract_problem(w, "bring the cup to me");
  Facts f = facts_of(text, "extracted.pddl");
  EXPECT_TRUE(f.init.count("(clamp-holds cup)"));
  EXPECT_TRUE(f.init.count("(not-clamp-open)"));
  EXPECT_FALSE(f.init.count("(position cup d)"));
  planner::PlannerResult r = plan(text);
  ASSERT_EQ(r.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(moves(r), (std::vector<std::string>{"a>b", "b>c"}));
  EXPECT_EQ(r.plan.steps.back().action, "drop-object");
}

TEST(Extract, OpeningTheStoreDoorConnectsTheStore) {
  RoutePlanner planner(small());
  Connectivity shut = connect_waypoints(small(), planner);
  EXPECT_EQ(shut.unreachable.size(), 3u);  // a-d, b-d, c-d
  EXPECT_FALSE(has_path(shut, "b", "d"));
  Connectivity open = connect_waypoints(small(), planner, std::set<std::string>{});
  EXPECT_TRUE(open.unreachable.empty());
  // b (4.5, 1.5) -> (2.5, 1.5) -> through the door -> d (2.5, 3.5): 4 m, 20 s.
  ASSERT_TRUE(path(open, "b", "d"));
  EXPECT_NEAR(path(open, "b", "d")->length_m, 4.0, 1e-9);
  EXPECT_EQ(path(open, "d", "b")->drive_time_s, 20);
  EXPECT_TRUE(has_path(open, "a", "d"));
  EXPECT_FALSE(has_path(open, "c", "d"));  // runs past b
  ASSERT_EQ(open.via.size(), 2u);
  EXPECT_EQ(open.via[0], (std::vector<std::string>{"a", "c", "b"}));
  EXPECT_EQ(open.via[1], (std::vector<std::string>{"c", "d", "b"}));
}

TEST(Extract, ApartmentHasTheSeedsCorridor) {
  RoutePlanner planner(apartment());
  Connectivity c = connect_waypoints(apartment(), planner);
  EXPECT_TRUE(c.unreachable.empty());
  for (auto [a, b] : {std::pair{"pt1", "pt2"}, {"pt2", "pt3"}, {"pt3", "pt4"}, {"pt4", "pt5"}}) {
    EXPECT_TRUE(has_path(c, a, b)) << a << " " << b;
    EXPECT_TRUE(has_path(c, b, a)) << b << " " << a;
  }
  EXPECT_FALSE(has_path(c, "pt2", "pt5"));  // through the corridor's waypoints
  EXPECT_FALSE(has_path(c, "pt3", "pt5"));
  for (const auto& p : c.paths) {
    EXPECT_EQ(p.drive_time_s, static_cast<int>(std::ceil(p.length_m / 0.2 - 1e-9))) << p.from << " " << p.to;
    EXPECT_EQ(path(c, p.to, p.from)->drive_time_s, p.drive_time_s);
  }
}

TEST(Extract, ClosingTheLivingRoomDoorLeavesTheHallDetour) {
  const World& w = apartment();
  RoutePlanner planner(w);
  Connectivity open = connect_waypoints(w, planner);
  Connectivity shut = connect_waypoints(w, planner, std::set<std::string>{"living-door"});
  EXPECT_TRUE(has_path(open, "pt4", "pt5"));
  EXPECT_FALSE(has_path(shut, "pt4", "pt5"));
  EXPECT_TRUE(has_path(shut, "pt9", "pt5"));
  EXPECT_TRUE(shut.unreachable.empty());
  // The way round from pt3 goes through the hall-door and the hall-living-door and passes no
  // waypoint closely: two doors, so no fact of its own (the domain's moves cross one door);
  // the plan goes by the hall's waypoint pt9, slower than the corridor was.
  EXPECT_FALSE(has_path(shut, "pt3", "pt5"));
  EXPECT_FALSE(has_path(open, "pt3", "pt5"));
  EXPECT_NE(std::find(shut.many_doors.begin(), shut.many_doors.end(),
                      std::vector<std::string>{"pt3", "pt5", "hall-door", "hall-living-door"}),
            shut.many_doors.end());
  ASSERT_TRUE(path(shut, "pt9", "pt5"));
  EXPECT_EQ(path(shut, "pt9", "pt5")->doors, (std::vector<std::string>{"hall-living-door"}));
  planner::PlannerResult before = plan(extract_problem(w, "bring migralgine to the person"));
  planner::PlannerResult after = plan(extract_problem(w, "bring migralgine to the person", std::set<std::string>{"living-door"}));
  ASSERT_EQ(before.outcome, planner::SearchOutcome::PlanFound);
  ASSERT_EQ(after.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(moves(after), (std::vector<std::string>{"pt1>pt2", "pt2>pt3", "pt3>pt9", "pt9>pt5"}));
  EXPECT_GT(after.cost, before.cost);
}

TEST(Extract, ClosingTheBathroomDoorCutsTheBathroomOff) {
  const World& w = apartment();
  RoutePlanner planner(w);
  Connectivity shut = connect_waypoints(w, planner, std::set<std::string>{"bathroom-door"});
  EXPECT_EQ(shut.unreachable.size(), 8u);  // pt8 and each of the other eight
  for (const auto& p : shut.paths) EXPECT_TRUE(p.from != "pt8" && p.to != "pt8");
}

TEST(Extract, TheSeedsGoalGivesTheSeedsPlan) {
  planner::PlannerResult r = plan(extract_problem(apartment(), "bring migralgine to the person"));
  ASSERT_EQ(r.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(r.plan.steps.size(), 14u);  // the length of the seed's Table 2
  EXPECT_EQ(moves(r), (std::vector<std::string>{"pt1>pt2", "pt2>pt3", "pt3>pt4", "pt4>pt5"}));
  EXPECT_EQ(r.plan.steps.back().action, "drop-object");
}

TEST(Extract, HandOverAndPutAwayPlan) {
  planner::PlannerResult hand = plan(extract_problem(apartment(), "Hand the glass of water to me"));
  ASSERT_EQ(hand.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(hand.plan.steps.back().action, "hand-over-object");
  planner::PlannerResult put = plan(extract_problem(apartment(), "put the book on the table"));
  ASSERT_EQ(put.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(put.plan.steps.back().action, "place-object-in-scene");
  EXPECT_EQ(moves(put).front(), "pt1>pt2");  // pt1 reaches the corridor only past the table
}

// Doors: with every door open the routes still say which door they cross; a closed door is a
// fact of the state, and the planner chooses between opening it and driving round by cost.
TEST(Extract, RoutesThroughADoorArePathThroughFacts) {
  const World& w = apartment();
  RoutePlanner planner(w);
  Connectivity c = connect_waypoints(w, planner, std::set<std::string>{});
  ASSERT_TRUE(path(c, "pt2", "pt3"));
  EXPECT_EQ(path(c, "pt2", "pt3")->doors, (std::vector<std::string>{"kitchen-door"}));
  EXPECT_EQ(path(c, "pt3", "pt2")->doors, (std::vector<std::string>{"kitchen-door"}));
  EXPECT_TRUE(path(c, "pt3", "pt4")->doors.empty());
  EXPECT_EQ(path(c, "pt4", "pt5")->doors, (std::vector<std::string>{"living-door"}));
  for (const auto& entry : c.many_doors) EXPECT_GE(entry.size(), 4u);
  Facts f = facts_of(write_problem(w, c, parse_goal(w, "bring migralgine to the person")), "doors.pddl");
  EXPECT_TRUE(f.init.count("(path-through pt2 pt3 kitchen-door)"));
  EXPECT_FALSE(f.init.count("(path pt2 pt3)"));
  EXPECT_TRUE(f.init.count("(path pt3 pt4)"));
  EXPECT_TRUE(f.init.count("(door-open kitchen-door)"));
  EXPECT_TRUE(f.init.count("(door-handle kitchen-door pt3)"));  // 0.55 m from its centre
  EXPECT_FALSE(f.init.count("(door-handle kitchen-door pt2)"));  // 1.5 m
  EXPECT_TRUE(f.init.count("(door-handle living-door pt4)"));
  EXPECT_TRUE(f.values.count("(door-opening-time kitchen-door) = 15"));
  EXPECT_TRUE(f.objects.count("kitchen-door - door"));
}

TEST(Extract, AClosedDoorIsOpenedOrDrivenRoundByCost) {
  World w = apartment();
  RoutePlanner planner(w);
  Connectivity c = connect_waypoints(w, planner, std::set<std::string>{});
  Goal g = parse_goal(w, "bring migralgine to the person");
  auto plan_with = [&](double opening_time) {
    for (Door& d : w.doors)
      if (d.name == "living-door") d.open = false, d.opening_time_s = opening_time;
    return plan(write_problem(w, c, g));
  };
  planner::PlannerResult open = plan_with(15);
  ASSERT_EQ(open.outcome, planner::SearchOutcome::PlanFound);
  auto opens = [](const planner::PlannerResult& r) {
    return std::any_of(r.plan.steps.begin(), r.plan.steps.end(), [](const plan::PlanStep& s) {
      return s.action == "open-door" && s.args.at(0) == "living-door" && s.args.at(1) == "pt4";
    });
  };
  EXPECT_TRUE(opens(open));
  EXPECT_EQ(moves(open), (std::vector<std::string>{"pt1>pt2", "pt2>pt3", "pt3>pt4", "pt4>pt5"}));
  planner::PlannerResult round = plan_with(600);
  ASSERT_EQ(round.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_FALSE(opens(round));
  EXPECT_NE(moves(round), moves(open));
  EXPECT_LT(round.cost, open.cost - 15 + 600);
  for (Door& d : w.doors)
    if (d.name == "living-door") d.openable = false;
  Facts f = facts_of(write_problem(w, c, g), "shut.pddl");
  EXPECT_TRUE(f.init.count("(door-closed living-door)"));
  EXPECT_FALSE(f.init.count("(door-handle living-door pt4)"));
}

std::string goal_error(const std::string& request) {
  try {
    parse_goal(apartment(), request);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Goal, ReadsEachKindOfRequest) {
  const World& w = apartment();
  EXPECT_EQ(parse_goal(w, "bring migralgine to the person").pddl, "(position migralgine pt5)");
  EXPECT_EQ(parse_goal(w, "Bring the Migraine Tablets to me.").pddl, "(position migralgine pt5)");
  EXPECT_EQ(parse_goal(w, "bring migralgine to my mouth").pddl, "(person-holds migralgine)");
  EXPECT_EQ(parse_goal(w, "hand the glass to the person").pddl, "(person-holds glass)");
  EXPECT_EQ(parse_goal(w, "give book to me").pddl, "(person-holds book)");
  EXPECT_EQ(parse_goal(w, "put the glass on the shelf").pddl, "(in-scene glass shelf)");
  EXPECT_EQ(parse_goal(w, "PUT glass of water IN counter").pddl, "(in-scene glass counter)");
  Goal g = parse_goal(w, "  (and (position book pt5) (person-holds glass))  ");
  EXPECT_EQ(g.pddl, "(and (position book pt5) (person-holds glass))");
  EXPECT_EQ(g.problem_name, "goal");
  EXPECT_EQ(parse_goal(w, "bring migralgine to the person").problem_name, "bring-migralgine-to-the-person");
}

TEST(Goal, ErrorsNameTheFieldAndTheKnownNames) {
  EXPECT_EQ(goal_error("bring aspirin to me"),
            "goal:1:7: error: unknown item 'aspirin' (known items: migralgine, glass, book)");
  EXPECT_EQ(goal_error("put the book on the sofa"),
            "goal:1:17: error: unknown scene 'sofa' (known scenes: table, counter, shelf)");
  EXPECT_EQ(goal_error("make coffee"),
            "goal:1:1: error: cannot read the goal 'make coffee': say 'bring ITEM to the person', 'hand ITEM to the "
            "person', 'put ITEM on SCENE', or give a PDDL goal in parentheses");
  EXPECT_NE(goal_error("bring migralgine").find("goal:1:1: error: cannot read the goal"), std::string::npos);
  EXPECT_EQ(goal_error("   "), "goal:1:1: error: the goal is empty: say what to do, e.g. 'bring migralgine to the person'");
  EXPECT_EQ(goal_error("(position migralgine pt5"), "goal:1:25: error: the PDDL goal is missing 1 ')'");
  EXPECT_EQ(goal_error("(a)) (b)"), "goal:1:4: error: this ')' closes nothing");
  EXPECT_EQ(goal_error("(a) b"), "goal:1:5: error: text after the end of the PDDL goal");
}

TEST(Goal, PddlGoalPlansThroughTheParser) {
  std::string text = extract_problem(apartment(), "(and (position migralgine pt9))");
  Facts f = facts_of(text, "extracted.pddl");
  EXPECT_EQ(f.goal, (std::set<std::string>{"(position migralgine pt9)"}));
}

}  // namespace
}  // namespace midas::world
