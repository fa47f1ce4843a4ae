#include <gtest/gtest.h>

#include "common/files.hpp"
#include "planner/ground.hpp"
#include "planner/mutex.hpp"
#include "planner/navigation.hpp"
#include "planner/planner.hpp"
#include "planner/reachability.hpp"
#include "planner/route_bound.hpp"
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

// Items can be put down anywhere (a scene `floor` at every waypoint) and grasped again: every
// drive ends where something can happen, and the optimal plans use that (an item chosen from the
// floor scene the arm already faces).
TEST(Navigation, KeepsPlansOptimalWhereItemsCanBePutDownAnywhere) {
  const std::vector<std::pair<std::string, fixtures::PddlPair>> grids = {
      {"3x3, one item", sam_grid(3, 3, {{{2, 0}, {0, 2}}}, true)},
      {"4x3, two items", sam_grid(4, 3, {{{3, 0}, {0, 2}}, {{1, 2}, {3, 2}}}, true)},
      {"4x4, two items crossing", sam_grid(4, 4, {{{3, 3}, {0, 1}}, {{0, 3}, {3, 0}}}, true)},
  };
  for (const auto& [name, p] : grids) {
    for (const std::string heuristic : {"lmcut", "hmax"}) {
      PlannerResult full = solve_with(p, heuristic, false);
      PlannerResult compressed = solve_with(p, heuristic, true);
      ASSERT_EQ(full.outcome, SearchOutcome::PlanFound) << name;
      ASSERT_EQ(compressed.outcome, SearchOutcome::PlanFound) << name;
      EXPECT_EQ(compressed.cost, full.cost) << name << ", " << heuristic;
      EXPECT_TRUE(compressed.route_bound) << name;
      EXPECT_LT(compressed.search.expanded, full.search.expanded) << name << ", " << heuristic;
      Validation v = validate(p.domain, p.problem, compressed.plan);
      EXPECT_TRUE(v.valid) << name << ": " << v.message;
      EXPECT_EQ(v.cost, compressed.cost) << name;
    }
  }
}

// Facing the floor scene is possible at every waypoint, the same operator but for the place: it
// makes no place a target, so from the start (the arm in its transport pose) the robot drives
// only to where the items lie.
TEST(Navigation, AnOperatorTheSameAtEveryPlaceMakesNoTarget) {
  auto p = sam_grid(4, 4, {{{3, 3}, {0, 1}}, {{0, 3}, {3, 0}}}, true);
  Task task = ground(p.domain, p.problem);
  Navigation nav(task);
  ASSERT_EQ(nav.variables(), 1);
  std::vector<Word> init(static_cast<std::size_t>((task.num_facts() + 63) / 64), 0);
  for (FactId f : task.init) set(init.data(), f);
  auto fact = [&](const std::string& name) {
    auto it = std::find(task.facts.begin(), task.facts.end(), name);
    EXPECT_NE(it, task.facts.end()) << name;
    return static_cast<FactId>(it - task.facts.begin());
  };
  clear(init.data(), fact("(arm-pose ptrest rotrest)"));
  set(init.data(), fact("(arm-pose ptrt rotrt)"));
  std::vector<MacroMove> macros;
  nav.macros(init.data(), macros);
  std::vector<std::string> targets;
  for (const MacroMove& m : macros) targets.push_back(task.facts[m.to]);
  std::sort(targets.begin(), targets.end());
  EXPECT_EQ(targets, (std::vector<std::string>{"(mobile-base w0-3 abm)", "(mobile-base w3-3 abm)"}));
}

// The route bound, and its bounds for the states macro moves reach, never exceed the cost still
// to go along an optimal plan (found without compression).
TEST(RouteBound, NeverOverestimatesAlongAnOptimalPlan) {
  const std::vector<std::pair<std::string, fixtures::PddlPair>> grids = {
      {"4x3, two items, anywhere", sam_grid(4, 3, {{{3, 0}, {0, 2}}, {{1, 2}, {3, 2}}}, true)},
      {"4x4, two items crossing, anywhere", sam_grid(4, 4, {{{3, 3}, {0, 1}}, {{0, 3}, {3, 0}}}, true)},
      {"4x4, two items crossing", sam_grid(4, 4, {{{3, 3}, {0, 1}}, {{0, 3}, {3, 0}}})},
  };
  for (const auto& [name, p] : grids) {
    PlannerResult optimal = solve_with(p, "lmcut", false);
    ASSERT_EQ(optimal.outcome, SearchOutcome::PlanFound) << name;
    Task task = ground(p.domain, p.problem);
    auto mutexes = Mutexes::compute(task);
    ASSERT_TRUE(mutexes.has_value());
    Navigation nav(task);
    ASSERT_EQ(nav.variables(), 1) << name;
    RouteBound bound(task, nav, "lmcut", &*mutexes);
    const int words = (task.num_facts() + 63) / 64;
    std::vector<Word> state(static_cast<std::size_t>(words), 0);
    for (FactId f : task.init) set(state.data(), f);
    bound.choose_arrivals(state.data());
    // The plan's states and operators on the ground task.
    std::vector<std::vector<Word>> states{state};
    std::vector<OperatorId> ops;
    for (const auto& step : optimal.plan.steps) {
      std::string wanted = step.action;
      for (const auto& a : step.args) wanted += " " + a;
      OperatorId found = -1;
      for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()) && found < 0; ++o)
        if (task.operators[o].name() == wanted) found = o;
      ASSERT_GE(found, 0) << name << ": " << wanted;
      for (FactId f : task.operators[found].del) clear(state.data(), f);
      for (FactId f : task.operators[found].add) set(state.data(), f);
      states.push_back(state);
      ops.push_back(found);
    }
    std::vector<Cost> to_go(states.size(), 0);
    for (std::size_t i = ops.size(); i-- > 0;) to_go[i] = to_go[i + 1] + task.operators[ops[i]].cost;
    int runs = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      Cost h = bound.evaluate(states[i].data());
      EXPECT_LE(h, to_go[i]) << name << ", state " << i;
      Cost fixed = bound.fixed_part();
      if (i == ops.size() || !nav.is_move(ops[i]) || (i > 0 && nav.is_move(ops[i - 1]))) continue;
      // A maximal run of moves from state i to state j.
      std::size_t j = i;
      while (j < ops.size() && nav.is_move(ops[j])) ++j;
      ++runs;
      ASSERT_TRUE(bound.prepare_moved(states[i].data(), fixed)) << name;
      int place = nav.current_place(0, states[j].data());
      EXPECT_LE(bound.moved(0, place), to_go[j]) << name << ", run " << i << " to " << j;
      EXPECT_LE(bound.evaluate_moved(states[j].data(), fixed), to_go[j]) << name << ", run " << i << " to " << j;
    }
    EXPECT_GE(runs, 3) << name;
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
