// SAM's package (examples/sam) turns a home and a request into the problem it plans: the binding
// over the home graph against a problem written by hand for a small world, an item in the clamp,
// routes through doors as path-through facts, a closed door opened or driven round by cost, and
// the plans of the seed's requests.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../support/sam_problem.hpp"
#include "common/files.hpp"
#include "package/typed_problem.hpp"
#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "world/world_file.hpp"

namespace midas::package {
namespace {

const std::string kSource = MIDAS_SOURCE_DIR;

const pddl::Domain& sam() {
  static const pddl::Domain d = pddl::parse_domain(read_file(kSource + "/examples/sam/domain.pddl"), "domain.pddl");
  return d;
}

const world::World& small() {
  static const world::World w = world::load_world(kSource + "/tests/data/world/small/world.yaml");
  return w;
}

const world::World& apartment() {
  static const world::World w = world::load_world(kSource + "/examples/sam/world.yaml");
  return w;
}

// A problem as sets of strings, so that two problems that say the same compare equal.
struct Facts {
  std::string name;
  std::set<std::string> objects, init, values, goal;
  bool metric = false;
};

Facts facts_of(const pddl::Problem& p) {
  const pddl::Domain& d = sam();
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

Facts facts_of(const world::World& w, const std::string& request) { return facts_of(testing::sam_problem(w, request)); }

planner::PlannerResult plan(const world::World& w, const std::string& request) {
  return planner::solve(sam(), testing::sam_problem(w, request), planner::PlannerOptions{});
}

// The moves of a plan as "a>b" strings.
std::vector<std::string> moves(const planner::PlannerResult& r) {
  std::vector<std::string> out;
  for (const auto& s : r.plan.steps)
    if (s.action == "move-mobile-base" || s.action == "move-through-door") out.push_back(s.args.at(0) + ">" + s.args.at(1));
  return out;
}

TEST(SamProblem, SmallWorldMatchesTheHandWrittenProblem) {
  pddl::Problem p = testing::sam_problem(small(), "bring migralgine to the person");
  Facts got = facts_of(p);
  Facts want = facts_of(pddl::parse_problem(sam(), read_file(kSource + "/tests/data/world/small/expected-bring.pddl"),
                                            "expected-bring.pddl"));
  EXPECT_EQ(got.name, want.name);
  EXPECT_EQ(got.objects, want.objects);
  EXPECT_EQ(got.init, want.init);
  EXPECT_EQ(got.values, want.values);
  EXPECT_EQ(got.goal, want.goal);
  EXPECT_TRUE(got.metric);
  // The same world and request give the same text, byte for byte.
  EXPECT_EQ(problem_text(sam(), p), problem_text(sam(), testing::sam_problem(small(), "bring migralgine to the person")));
}

TEST(SamProblem, AnItemInTheClampAtTheStart) {
  world::World w = small();
  w.robot.holding = "cup";
  w.items[1].waypoint.clear();
  Facts f = facts_of(w, "bring the cup to me");
  EXPECT_TRUE(f.init.count("(clamp-holds cup)"));
  EXPECT_TRUE(f.init.count("(not-clamp-open)"));
  EXPECT_FALSE(f.init.count("(clamp-empty)"));  // the clamp cannot be opened to grasp another
  EXPECT_FALSE(f.init.count("(position cup d)"));
  planner::PlannerResult r = plan(w, "bring the cup to me");
  ASSERT_EQ(r.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(moves(r), (std::vector<std::string>{"a>b", "b>c"}));
  EXPECT_EQ(r.plan.steps.back().action, "drop-object");
}

TEST(SamProblem, TheSeedsGoalGivesTheSeedsPlan) {
  planner::PlannerResult r = plan(apartment(), "bring migralgine to the person");
  ASSERT_EQ(r.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(r.plan.steps.size(), 14u);  // the length of the seed's Table 2
  EXPECT_EQ(moves(r), (std::vector<std::string>{"pt1>pt2", "pt2>pt3", "pt3>pt4", "pt4>pt5"}));
  EXPECT_EQ(r.plan.steps.back().action, "drop-object");
}

TEST(SamProblem, HandOverAndPutAwayPlan) {
  planner::PlannerResult hand = plan(apartment(), "Hand the glass of water to me");
  ASSERT_EQ(hand.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(hand.plan.steps.back().action, "hand-over-object");
  planner::PlannerResult put = plan(apartment(), "put the book on the table");
  ASSERT_EQ(put.outcome, planner::SearchOutcome::PlanFound);
  EXPECT_EQ(put.plan.steps.back().action, "place-object-in-scene");
  EXPECT_EQ(moves(put).front(), "pt1>pt2");  // pt1 reaches the corridor only past the table
}

TEST(SamProblem, RoutesThroughADoorArePathThroughFacts) {
  Facts f = facts_of(apartment(), "bring migralgine to the person");
  EXPECT_TRUE(f.init.count("(path-through pt2 pt3 kitchen-door)"));
  EXPECT_FALSE(f.init.count("(path pt2 pt3)"));
  EXPECT_TRUE(f.init.count("(path pt3 pt4)"));
  EXPECT_TRUE(f.init.count("(door-open kitchen-door)"));
  EXPECT_TRUE(f.init.count("(door-handle kitchen-door pt3)"));   // 0.55 m from its centre
  EXPECT_FALSE(f.init.count("(door-handle kitchen-door pt2)"));  // 1.5 m
  EXPECT_TRUE(f.init.count("(door-handle living-door pt4)"));
  EXPECT_TRUE(f.values.count("(door-opening-time kitchen-door) = 15"));
  EXPECT_TRUE(f.objects.count("kitchen-door - door"));
}

// A closed door is a fact of the state: the planner opens it or drives round, by cost.
TEST(SamProblem, AClosedDoorIsOpenedOrDrivenRoundByCost) {
  world::World w = apartment();
  auto plan_with = [&](double opening_time) {
    for (world::Door& d : w.doors)
      if (d.name == "living-door") d.open = false, d.opening_time_s = opening_time;
    return plan(w, "bring migralgine to the person");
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
  for (world::Door& d : w.doors)
    if (d.name == "living-door") d.openable = false;
  Facts f = facts_of(w, "bring migralgine to the person");
  EXPECT_TRUE(f.init.count("(door-closed living-door)"));
  EXPECT_FALSE(f.init.count("(door-handle living-door pt4)"));
}

TEST(SamProblem, APddlGoalIsTakenAsItIs) {
  Facts f = facts_of(apartment(), "(and (position migralgine pt9))");
  EXPECT_EQ(f.goal, (std::set<std::string>{"(position migralgine pt9)"}));
}

}  // namespace
}  // namespace midas::package
