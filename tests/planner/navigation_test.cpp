#include <gtest/gtest.h>

#include "common/files.hpp"
#include "planner/ground.hpp"
#include "planner/navigation.hpp"
#include "planner/planner.hpp"
#include "planner/reachability.hpp"
#include "planner/validate.hpp"
#include "tasks.hpp"

using namespace midas;
using namespace midas::planner;
using fixtures::Carry;
using fixtures::Cell;
using fixtures::sam_grid;

namespace {

PlannerResult solve_with(const fixtures::PddlPair& p, const std::string& heuristic, bool navigation) {
  PlannerOptions o;
  o.heuristic = heuristic;
  o.search.navigation = navigation;
  return solve(p.domain, p.problem, o);
}

// Moves on roads need the car, moves on rails the train, and a place-free switch changes which:
// a run of moves can then not be merged across a switch, so no compression is allowed.
const char* kModesDomain = R"(
(define (domain modes) (:requirements :strips)
  (:predicates (at ?p) (road ?a ?b) (rail ?a ?b) (car) (train) (done ?p))
  (:action drive :parameters (?a ?b) :precondition (and (at ?a) (road ?a ?b) (car))
    :effect (and (not (at ?a)) (at ?b)))
  (:action ride :parameters (?a ?b) :precondition (and (at ?a) (rail ?a ?b) (train))
    :effect (and (not (at ?a)) (at ?b)))
  (:action to-train :precondition (car) :effect (and (not (car)) (train)))
  (:action to-car :precondition (train) :effect (and (not (train)) (car)))
  (:action work :parameters (?p) :precondition (at ?p) :effect (done ?p)))
)";
const char* kModesProblem = R"(
(define (problem p) (:domain modes) (:objects a b c d e)
  (:init (at a) (car) (road a b) (road b c) (rail c d) (rail d e) (road b a) (road c b) (rail d c) (rail e d))
  (:goal (done e)))
)";

// Two trucks on a line of six places, one package: either truck may carry it.
const char* kTrucksDomain = R"(
(define (domain trucks) (:requirements :strips :typing)
  (:types place truck package)
  (:predicates (at ?t - truck ?p - place) (link ?a ?b - place) (in ?o - package ?t - truck) (lies ?o - package ?p - place))
  (:action drive :parameters (?t - truck ?a ?b - place) :precondition (and (at ?t ?a) (link ?a ?b))
    :effect (and (not (at ?t ?a)) (at ?t ?b)))
  (:action load :parameters (?o - package ?t - truck ?p - place) :precondition (and (at ?t ?p) (lies ?o ?p))
    :effect (and (not (lies ?o ?p)) (in ?o ?t)))
  (:action unload :parameters (?o - package ?t - truck ?p - place) :precondition (and (at ?t ?p) (in ?o ?t))
    :effect (and (not (in ?o ?t)) (lies ?o ?p))))
)";
const char* kTrucksProblem = R"(
(define (problem two) (:domain trucks) (:objects p0 p1 p2 p3 p4 p5 - place t1 t2 - truck box - package)
  (:init (at t1 p0) (at t2 p5) (lies box p2)
         (link p0 p1) (link p1 p2) (link p2 p3) (link p3 p4) (link p4 p5)
         (link p1 p0) (link p2 p1) (link p3 p2) (link p4 p3) (link p5 p4))
  (:goal (lies box p4)))
)";

}  // namespace

TEST(Navigation, FindsTheBaseOfSamAndNotTheArm) {
  auto p = fixtures::sam();
  Task task = ground(p.domain, p.problem);
  Navigation nav(task);
  ASSERT_EQ(nav.variables(), 1);
  EXPECT_EQ(nav.places(0), 5);  // pt1 .. pt5
  int moves = 0;
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
    const std::string& action = task.operators[o].action;
    EXPECT_EQ(nav.is_move(o), action == "move-mobile-base") << task.operators[o].name();
    moves += nav.is_move(o);
  }
  EXPECT_GT(moves, 0);
}

TEST(Navigation, LeavesMovesThatAskDifferentThingsOfPlaceFreeOperatorsAlone) {
  auto p = fixtures::parse_pair(kModesDomain, kModesProblem);
  Task task = ground(p.domain, p.problem);
  EXPECT_TRUE(Navigation(task).empty());
  PlannerResult r = solve(p.domain, p.problem, {});
  ASSERT_EQ(r.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(r.cost, 6);  // drive, drive, to-train, ride, ride, work
  EXPECT_EQ(r.search.navigation_variables, 0);
}

TEST(Navigation, KeepsPlansOptimalAndValidOnGrids) {
  const std::vector<std::pair<std::string, fixtures::PddlPair>> grids = {
      {"3x3, one item", sam_grid(3, 3, {{{2, 0}, {0, 2}}})},
      {"4x3, two items", sam_grid(4, 3, {{{3, 0}, {0, 2}}, {{1, 2}, {3, 2}}})},
      {"4x4, two items crossing", sam_grid(4, 4, {{{3, 3}, {0, 1}}, {{0, 3}, {3, 0}}})},
  };
  for (const auto& [name, p] : grids) {
    for (const std::string heuristic : {"lmcut", "hmax"}) {
      PlannerResult full = solve_with(p, heuristic, false);
      PlannerResult compressed = solve_with(p, heuristic, true);
      ASSERT_EQ(full.outcome, SearchOutcome::PlanFound) << name;
      ASSERT_EQ(compressed.outcome, SearchOutcome::PlanFound) << name;
      EXPECT_EQ(compressed.cost, full.cost) << name << ", " << heuristic;
      EXPECT_EQ(compressed.search.navigation_variables, 1) << name;
      EXPECT_GT(compressed.search.macro_moves, 0u) << name;
      EXPECT_LT(compressed.search.expanded, full.search.expanded) << name << ", " << heuristic;
      // The macro moves come back as the real drives, one waypoint at a time.
      Validation v = validate(p.domain, p.problem, compressed.plan);
      EXPECT_TRUE(v.valid) << name << ": " << v.message;
      EXPECT_EQ(v.cost, compressed.cost) << name;
    }
  }
}

TEST(Navigation, KeepsTheCheaperDetourAndTheSeedsPlan) {
  // One long road (10) or five short ones (1 each) from a to f.
  auto roads = fixtures::parse_pair(fixtures::kRoadsDomain, R"(
(define (problem detour) (:domain roads) (:objects a b c d e f - place)
  (:init (at a) (road a f) (road a b) (road b c) (road c d) (road d e) (road e f) (= (length a f) 10)
         (= (length a b) 1) (= (length b c) 1) (= (length c d) 1) (= (length d e) 1) (= (length e f) 1)
         (= (total-cost) 0))
  (:goal (at f)) (:metric minimize (total-cost))))");
  PlannerResult detour = solve(roads.domain, roads.problem, {});
  EXPECT_EQ(detour.search.navigation_variables, 1);
  EXPECT_EQ(detour.cost, 5);
  EXPECT_EQ(detour.plan.steps.size(), 5u);
  EXPECT_TRUE(validate(roads.domain, roads.problem, detour.plan).valid);
  auto sam = fixtures::sam();
  PlannerResult seed = solve(sam.domain, sam.problem, {});
  EXPECT_EQ(seed.plan.steps.size(), 14u);
  EXPECT_TRUE(validate(sam.domain, sam.problem, seed.plan).valid);
}

TEST(Navigation, CountsTheTravelApartOnlyWhereThatSaysMore) {
  // One robot: its visits are landmarks, and the route bound is kept.
  auto grid = sam_grid(4, 3, {{{3, 0}, {0, 2}}, {{1, 2}, {3, 2}}});
  PlannerResult one = solve(grid.domain, grid.problem, {});
  EXPECT_TRUE(one.route_bound);
  // Two trucks that could both fetch the box: no place is a landmark of either, so the plain
  // heuristic says more and is kept; the plan is the same either way.
  auto trucks = fixtures::parse_pair(kTrucksDomain, kTrucksProblem);
  PlannerResult two = solve(trucks.domain, trucks.problem, {});
  EXPECT_EQ(two.search.navigation_variables, 2);
  EXPECT_FALSE(two.route_bound);
  EXPECT_EQ(two.cost, 6);  // t1 drives p0 -> p2, loads, drives to p4, unloads (or t2 the other way)
  EXPECT_EQ(solve_with(trucks, "lmcut", false).cost, 6);
  EXPECT_TRUE(validate(trucks.domain, trucks.problem, two.plan).valid);
}

TEST(RelaxedReachability, TellsWhetherTheGoalSurvivesLosingAFact) {
  auto p = fixtures::parse_pair(fixtures::kTokenDomain, fixtures::kTokenProblem);
  Task task = ground(p.domain, p.problem);
  ASSERT_EQ(task.init.size(), 1u);
  const FactId token = task.init[0];
  std::vector<Word> state(1, 0);
  set(state.data(), token);
  std::vector<char> none(task.num_facts(), 0);
  RelaxedReachability probe(task);
  probe.reset(state.data(), none, {});
  EXPECT_TRUE(probe.goal_reached());  // relaxed, one token serves both goals
  probe.reset(state.data(), none, {token});
  EXPECT_FALSE(probe.goal_reached());
  EXPECT_TRUE(probe.goal_reached_with({token}));
  EXPECT_FALSE(probe.goal_reached());  // the trial was undone
}
