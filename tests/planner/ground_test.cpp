#include <gtest/gtest.h>

#include <algorithm>

#include "planner/ground.hpp"
#include "tasks.hpp"

using namespace midas;
using namespace midas::planner;

namespace {

bool has_operator(const Task& t, const std::string& name) {
  return std::any_of(t.operators.begin(), t.operators.end(), [&](const Operator& o) { return o.name() == name; });
}

}  // namespace

TEST(Grounding, InstantiatesOnlyReachableOperators) {
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain, fixtures::kRoadsProblem);
  GroundStats stats;
  Task t = ground(p.domain, p.problem, &stats);
  // Five roads, so five drives, not the 25 of the cross product of places.
  EXPECT_EQ(stats.reachable_operators, 5u);
  EXPECT_TRUE(has_operator(t, "drive a c"));
  EXPECT_FALSE(has_operator(t, "drive c a"));
  // Static facts (road ...) are gone from the task: only (at ?) facts remain.
  for (const auto& f : t.facts) EXPECT_EQ(f.rfind("(at ", 0), 0u) << f;
  EXPECT_FALSE(t.unit_cost);
}

TEST(Grounding, PrunesOperatorsThatCannotMatterToTheGoal) {
  auto p = fixtures::parse_pair(fixtures::kBlocksDomain, fixtures::kSussman);
  Task t = ground(p.domain, p.problem);
  // Every blocks operator touches facts the goal depends on, so none is pruned. Without
  // equality, (stack a a) is reachable in the relaxation (holding a, clear a), so stack and
  // unstack have 9 instances each. No metric: unit costs.
  EXPECT_TRUE(t.unit_cost);
  EXPECT_EQ(t.operators.size(), 3u + 3u + 9u + 9u);
}

TEST(Grounding, DetectsAGoalThatCanNeverHold) {
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain,
                               "(define (problem x) (:domain roads) (:objects a b - place) (:init (at a))"
                               " (:goal (at b)) (:metric minimize (total-cost)))");
  Task t = ground(p.domain, p.problem);
  EXPECT_TRUE(t.trivially_unsolvable);
  EXPECT_NE(t.unsolvable_reason.find("(at b)"), std::string::npos);
}

TEST(Grounding, KeepsNegativePreconditionsOnFluents) {
  auto p = fixtures::parse_pair(fixtures::kLampDomain, fixtures::kLampProblem2);
  Task t = ground(p.domain, p.problem);
  auto on = std::find_if(t.operators.begin(), t.operators.end(), [](const Operator& o) { return o.action == "switch-on"; });
  ASSERT_NE(on, t.operators.end());
  ASSERT_EQ(on->pre_neg.size(), 1u);
  EXPECT_EQ(t.facts[on->pre_neg[0]], "(on)");
}

TEST(Grounding, ReportsACostTermWithoutAValue) {
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain,
                               "(define (problem x) (:domain roads) (:objects a b - place) (:init (at a) (road a b))"
                               " (:goal (at b)) (:metric minimize (total-cost)))");
  try {
    ground(p.domain, p.problem);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no value for (length a b)"), std::string::npos) << e.what();
  }
}

TEST(Grounding, SamTaskIsSmall) {
  auto p = fixtures::sam();
  GroundStats stats;
  Task t = ground(p.domain, p.problem, &stats);
  // Moves exist only along the corridor's eight path facts.
  int moves = static_cast<int>(std::count_if(t.operators.begin(), t.operators.end(),
                                             [](const Operator& o) { return o.action == "move-mobile-base"; }));
  EXPECT_EQ(moves, 8);
  EXPECT_TRUE(has_operator(t, "move-mobile-base pt1 pt2 ptrt rotrt abm"));
  EXPECT_FALSE(has_operator(t, "move-mobile-base pt1 pt3 ptrt rotrt abm"));
}
