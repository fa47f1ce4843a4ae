#include <gtest/gtest.h>

#include "plan/plan_io.hpp"
#include "planner/ground.hpp"
#include "planner/heuristic.hpp"
#include "planner/planner.hpp"
#include "planner/symmetry.hpp"
#include "planner/validate.hpp"
#include "tasks.hpp"

using namespace midas;
using namespace midas::planner;

namespace {

PlannerResult solve_with(const fixtures::PddlPair& p, const std::string& heuristic) {
  PlannerOptions o;
  o.heuristic = heuristic;
  return solve(p.domain, p.problem, o);
}

class EveryHeuristic : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(EveryHeuristic, FindsTheSeedsPlanLengthForSam) {
  auto p = fixtures::sam();
  PlannerResult r = solve_with(p, GetParam());
  ASSERT_EQ(r.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(r.plan.steps.size(), 14u);  // Table 2: instants 0 to 13
  EXPECT_EQ(r.cost, 14);
  EXPECT_TRUE(validate(p.domain, p.problem, r.plan).valid);
  EXPECT_EQ(r.plan.steps.back().action, "drop-object");
  EXPECT_EQ(r.plan.steps.back().args[1], "pt5");
}

TEST_P(EveryHeuristic, SolvesTheSussmanAnomalyOptimally) {
  auto p = fixtures::parse_pair(fixtures::kBlocksDomain, fixtures::kSussman);
  PlannerResult r = solve_with(p, GetParam());
  ASSERT_EQ(r.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(r.cost, 6);
  EXPECT_TRUE(validate(p.domain, p.problem, r.plan).valid);
}

TEST_P(EveryHeuristic, PrefersTheCheaperDetourOverTheShorterRoad) {
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain, fixtures::kRoadsProblem);
  PlannerResult r = solve_with(p, GetParam());
  ASSERT_EQ(r.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(r.cost, 3);
  ASSERT_EQ(r.plan.steps.size(), 3u);
  EXPECT_EQ(r.plan.steps[0].ground_name(), "drive a c");
  EXPECT_EQ(r.plan.steps[0].duration, 1);
  EXPECT_EQ(r.plan.steps[2].start, 2);
}

TEST_P(EveryHeuristic, ProvesUnsolvableByExhaustingTheStates) {
  auto p = fixtures::parse_pair(fixtures::kTokenDomain, fixtures::kTokenProblem);
  PlannerOptions o;
  o.heuristic = GetParam();
  o.mutexes = false;  // h^2 would refute the goal before search (below)
  PlannerResult r = solve(p.domain, p.problem, o);
  EXPECT_EQ(r.outcome, SearchOutcome::Unsolvable);
  EXPECT_TRUE(r.plan.steps.empty());
}

TEST_P(EveryHeuristic, HonoursNegativePreconditionsAndGoals) {
  auto p = fixtures::parse_pair(fixtures::kLampDomain, fixtures::kLampProblem2);
  PlannerResult r = solve_with(p, GetParam());
  ASSERT_EQ(r.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(r.cost, 4);  // on, off, on, finish
  auto q = fixtures::parse_pair(fixtures::kLampDomain, fixtures::kLampProblem);
  EXPECT_EQ(solve_with(q, GetParam()).outcome, SearchOutcome::Unsolvable);
}

INSTANTIATE_TEST_SUITE_P(Planner, EveryHeuristic, ::testing::ValuesIn(heuristics().names()));

TEST(HeuristicRegistry, ListsEachOnceWithTheDefaultFirstAndRefusesOtherNames) {
  ASSERT_EQ(heuristics().names(), (std::vector<std::string>{"lmcut", "hmax", "blind"}));
  EXPECT_EQ(heuristics().default_entry().name, kDefaultHeuristic);
  EXPECT_EQ(PlannerOptions{}.heuristic, kDefaultHeuristic);
  for (const auto& k : heuristics().entries()) {
    EXPECT_FALSE(k.help.empty()) << k.name;
    EXPECT_NE(heuristics().help("lmcut").find(k.name + (k.name == "lmcut" ? " (default): " : ": ") + k.help),
              std::string::npos);
  }
  EXPECT_FALSE(heuristics().at("blind").under_route_bound);
  EXPECT_TRUE(heuristics().at("hmax").under_route_bound);
  EXPECT_EQ(heuristics().find("ff"), nullptr);
  auto p = fixtures::sam();
  Task t = ground(p.domain, p.problem);
  try {
    make_heuristic("ff", t);
    ADD_FAILURE() << "an unknown name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown heuristic 'ff'; known: lmcut, hmax, blind");
  }
}

TEST(Heuristics, AreAdmissibleAndOrderedOnTheInitialState) {
  auto p = fixtures::sam();
  Task t = ground(p.domain, p.problem);
  std::vector<Word> s((t.num_facts() + 63) / 64, 0);
  for (int f : t.init) set(s.data(), f);
  Cost blind = make_heuristic("blind", t)->evaluate(s.data());
  Cost hmax = make_heuristic("hmax", t)->evaluate(s.data());
  Cost lmcut = make_heuristic("lmcut", t)->evaluate(s.data());
  EXPECT_EQ(blind, 1);
  EXPECT_LE(hmax, lmcut);  // LM-cut dominates h^max
  EXPECT_LE(lmcut, 14);    // and never exceeds the optimum
  EXPECT_GT(lmcut, hmax);
}

TEST(Search, StubbornSetsPruneIndependentOrderingsAndKeepPlansOptimal) {
  // Four independent lamps: without pruning A* may try every order of switching them on.
  auto p = fixtures::parse_pair(
      "(define (domain lamps) (:predicates (on ?l)) (:action switch :parameters (?l) :precondition (and)"
      " :effect (on ?l)))",
      "(define (problem four) (:domain lamps) (:objects a b c d) (:init) (:goal (and (on a) (on b) (on c) (on d))))");
  PlannerOptions with, without;
  with.heuristic = without.heuristic = "blind";
  without.search.stubborn_sets = false;
  PlannerResult pruned = solve(p.domain, p.problem, with);
  PlannerResult full = solve(p.domain, p.problem, without);
  ASSERT_EQ(pruned.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(pruned.cost, 4);
  EXPECT_EQ(full.cost, 4);
  EXPECT_GT(pruned.search.pruned, 0u);
  EXPECT_EQ(full.search.pruned, 0u);
  EXPECT_LT(pruned.search.generated, full.search.generated);
}

TEST(Search, StubbornSetsDoNotChangeOptimalCosts) {
  for (auto [domain, problem, cost] : {std::tuple{fixtures::kBlocksDomain, fixtures::kSussman, 6},
                                       std::tuple{fixtures::kRoadsDomain, fixtures::kRoadsProblem, 3},
                                       std::tuple{fixtures::kLampDomain, fixtures::kLampProblem2, 4}}) {
    auto p = fixtures::parse_pair(domain, problem);
    for (bool stubborn : {true, false}) {
      PlannerOptions o;
      o.search.stubborn_sets = stubborn;
      EXPECT_EQ(solve(p.domain, p.problem, o).cost, cost) << problem;
    }
  }
}

namespace {

// Gripper with four balls and two hands: the balls are interchangeable, and so are the hands.
const char* kGripperDomain = R"(
(define (domain gripper) (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (gripper ?g) (at-robby ?r) (at ?b ?r) (free ?g) (carry ?o ?g))
  (:action move :parameters (?from ?to) :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj ?room ?gripper)
    :precondition (and (ball ?obj) (room ?room) (gripper ?gripper) (carry ?obj ?gripper) (at-robby ?room))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
)";
const char* kGripperProblem = R"(
(define (problem four) (:domain gripper) (:objects rooma roomb ball1 ball2 ball3 ball4 left right)
  (:init (room rooma) (room roomb) (ball ball1) (ball ball2) (ball ball3) (ball ball4) (gripper left) (gripper right)
         (at-robby rooma) (free left) (free right) (at ball1 rooma) (at ball2 rooma) (at ball3 rooma) (at ball4 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb) (at ball3 roomb) (at ball4 roomb))))
)";

}  // namespace

TEST(Symmetry, FindsTheInterchangeableObjects) {
  auto p = fixtures::parse_pair(kGripperDomain, kGripperProblem);
  Task t = ground(p.domain, p.problem);
  ObjectSymmetry sym(p.domain, p.problem, t);
  ASSERT_EQ(sym.classes().size(), 2u);  // the balls, the hands; not the rooms (the goal tells them apart)
  std::vector<std::string> names;
  for (int o : sym.classes()[0]) names.push_back(p.problem.objects[o].name);
  EXPECT_EQ(names, (std::vector<std::string>{"ball1", "ball2", "ball3", "ball4"}));
  EXPECT_EQ(sym.classes()[1].size(), 2u);
}

TEST(Symmetry, SearchesFewerStatesAndStillReturnsAnOptimalValidPlan) {
  auto p = fixtures::parse_pair(kGripperDomain, kGripperProblem);
  PlannerOptions with, without;
  without.search.symmetry = false;
  PlannerResult reduced = solve(p.domain, p.problem, with);
  PlannerResult full = solve(p.domain, p.problem, without);
  ASSERT_EQ(reduced.outcome, SearchOutcome::PlanFound);
  EXPECT_EQ(reduced.cost, 11);  // 4 picks, 4 drops, 3 moves
  EXPECT_EQ(full.cost, 11);
  EXPECT_EQ(reduced.symmetric_objects, 6);
  EXPECT_LT(reduced.search.expanded, full.search.expanded);
  // The plan is on the real objects: every ball reaches roomb.
  Validation v = validate(p.domain, p.problem, reduced.plan);
  EXPECT_TRUE(v.valid) << v.message;
}

namespace {

// Twelve blocks in a tower to reverse: far beyond a millisecond, or a megabyte, for blind search.
fixtures::PddlPair tower() {
  std::string objects, init = "(handempty) (ontable b0) (clear b11)", goal = "(ontable b11)";
  for (int i = 0; i < 12; ++i) objects += " b" + std::to_string(i);
  for (int i = 1; i < 12; ++i) {
    init += " (on b" + std::to_string(i) + " b" + std::to_string(i - 1) + ")";
    goal += " (on b" + std::to_string(i - 1) + " b" + std::to_string(i) + ")";
  }
  return fixtures::parse_pair(fixtures::kBlocksDomain, "(define (problem tower) (:domain blocks) (:objects" + objects +
                                                         ") (:init " + init + ") (:goal (and " + goal + ")))");
}

}  // namespace

TEST(Search, StopsAtTheTimeLimitWithoutAPlan) {
  auto p = tower();
  PlannerOptions o;
  o.heuristic = "blind";
  o.limits.time_seconds = 0.05;
  PlannerResult r = solve(p.domain, p.problem, o);
  EXPECT_EQ(r.outcome, SearchOutcome::TimeLimit);
  EXPECT_TRUE(r.plan.steps.empty());
}

TEST(Search, StopsAtTheMemoryLimitWithoutAPlan) {
  auto p = tower();
  PlannerOptions o;
  o.heuristic = "blind";
  o.limits.memory_bytes = 1 << 20;  // less than the process already holds: the first check stops it
  PlannerResult r = solve(p.domain, p.problem, o);
  EXPECT_EQ(r.outcome, SearchOutcome::MemoryLimit);
  EXPECT_TRUE(r.plan.steps.empty());
}

namespace {

// SAM's problem with another goal.
fixtures::PddlPair sam_with_goal(const std::string& goal) {
  std::string dir = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";
  std::string problem = read_file(dir + "problem.pddl");
  std::string old_goal = "(:goal (position migralgine pt5))";
  problem.replace(problem.find(old_goal), old_goal.size(), "(:goal " + goal + ")");
  return fixtures::parse_pair(read_file(dir + "domain.pddl"), problem);
}

}  // namespace

TEST(Mutexes, ProveGoalsThatCannotHoldTogetherUnsolvableBeforeSearch) {
  auto token = fixtures::parse_pair(fixtures::kTokenDomain, fixtures::kTokenProblem);
  PlannerResult r = solve(token.domain, token.problem, PlannerOptions{});
  EXPECT_EQ(r.outcome, SearchOutcome::Unsolvable);
  EXPECT_EQ(r.search.expanded, 0u);
  EXPECT_EQ(r.unsolvable_reason,
            "the goal (left) and (right) can never hold together: they do not both hold at the start, and every action "
            "that makes one of them true rules the other out (go-left needs (token), which never holds with (right); "
            "go-right needs (token), which never holds with (left))");
  // Issue 15: the person holds the item, and it lies at pt5 (19.5 s of LM-cut before).
  auto sam = sam_with_goal("(and (person-holds migralgine) (position migralgine pt5))");
  PlannerResult s = solve(sam.domain, sam.problem, PlannerOptions{});
  EXPECT_EQ(s.outcome, SearchOutcome::Unsolvable);
  EXPECT_EQ(s.search.expanded, 0u);
  EXPECT_NE(s.unsolvable_reason.find("(person-holds migralgine) and (position migralgine pt5) can never hold together"),
            std::string::npos)
      << s.unsolvable_reason;
  EXPECT_NE(s.unsolvable_reason.find("hand-over-object needs (clamp-holds migralgine), which never holds with "
                                     "(position migralgine pt5)"),
            std::string::npos)
      << s.unsolvable_reason;
  EXPECT_NE(s.unsolvable_reason.find("drop-object needs (clamp-holds migralgine), which never holds with "
                                     "(person-holds migralgine)"),
            std::string::npos)
      << s.unsolvable_reason;
  // Each goal fact alone is reachable.
  EXPECT_EQ(solve(sam_with_goal("(person-holds migralgine)").domain, sam_with_goal("(person-holds migralgine)").problem,
                  PlannerOptions{}).outcome,
            SearchOutcome::PlanFound);
}

TEST(Mutexes, DroppingOperatorsThatNeverApplyKeepsEveryCost) {
  std::vector<fixtures::PddlPair> tasks;
  tasks.push_back(fixtures::sam());
  tasks.push_back(fixtures::parse_pair(fixtures::kBlocksDomain, fixtures::kSussman));
  tasks.push_back(fixtures::parse_pair(fixtures::kRoadsDomain, fixtures::kRoadsProblem));
  tasks.push_back(sam_with_goal("(person-holds migralgine)"));
  tasks.push_back(sam_with_goal("(and (position migralgine pt1) (mobile-base pt5 abm))"));
  for (const std::string h : {"lmcut", "hmax"}) {
    for (const auto& t : tasks) {
      PlannerOptions with, without;
      with.heuristic = without.heuristic = h;
      without.mutexes = false;
      PlannerResult a = solve(t.domain, t.problem, with), b = solve(t.domain, t.problem, without);
      ASSERT_EQ(a.outcome, SearchOutcome::PlanFound);
      ASSERT_EQ(b.outcome, SearchOutcome::PlanFound);
      EXPECT_EQ(a.cost, b.cost) << t.problem.name;
      EXPECT_TRUE(a.mutexes_computed);
      EXPECT_GT(a.mutex_pairs, 0u);
      EXPECT_TRUE(validate(t.domain, t.problem, a.plan).valid);
    }
  }
}

TEST(Unreachable, NamesTheGoalFactAndThePreconditionChainThatBreaksFirst) {
  // Nothing leads to e: the goal is refused by the relaxed exploration, before any search.
  auto roads = fixtures::parse_pair(fixtures::kRoadsDomain,
                                    "(define (problem p) (:domain roads) (:objects a b e - place)"
                                    " (:init (at a) (road a b) (road b a)) (:goal (at e)))");
  PlannerResult r = solve(roads.domain, roads.problem, PlannerOptions{});
  EXPECT_EQ(r.outcome, SearchOutcome::Unsolvable);
  EXPECT_EQ(r.search.expanded, 0u);
  EXPECT_EQ(r.unsolvable_reason,
            "goal (at e) can never become true (not even ignoring what actions delete): drive needs (road ?a e), "
            "which is static and false for every object");
  // A chain: the door needs the key, the key lies in a room nobody reaches.
  const char* domain = R"(
(define (domain keys) (:requirements :strips :typing) (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (key-in ?r - room) (have-key) (open))
  (:action go :parameters (?a ?b - room) :precondition (and (at ?a) (door ?a ?b)) :effect (and (not (at ?a)) (at ?b)))
  (:action take :parameters (?r - room) :precondition (and (at ?r) (key-in ?r)) :effect (have-key))
  (:action unlock :precondition (have-key) :effect (open))))";
  auto keys = fixtures::parse_pair(domain, "(define (problem p) (:domain keys) (:objects a b c - room)"
                                           " (:init (at a) (door a b) (door b a) (key-in c)) (:goal (open)))");
  PlannerResult k = solve(keys.domain, keys.problem, PlannerOptions{});
  EXPECT_EQ(k.outcome, SearchOutcome::Unsolvable);
  EXPECT_EQ(k.unsolvable_reason,
            "goal (open) can never become true (not even ignoring what actions delete): unlock needs (have-key), which "
            "can never become true: take needs (at c), which can never become true: go needs (door ?a c), which is "
            "static and false for every object");
  // A static goal fact that is false.
  auto static_goal = fixtures::parse_pair(fixtures::kRoadsDomain,
                                          "(define (problem p) (:domain roads) (:objects a b - place)"
                                          " (:init (at a) (road a b)) (:goal (road b a)))");
  EXPECT_EQ(solve(static_goal.domain, static_goal.problem, PlannerOptions{}).unsolvable_reason,
            "goal (road b a) can never become true: it is static (no action changes it) and false initially");
}

TEST(GoalAlreadyHolds, IsTheEmptyPlanOfCostZero) {
  auto roads = fixtures::parse_pair(fixtures::kRoadsDomain,
                                    "(define (problem p) (:domain roads) (:objects a b - place)"
                                    " (:init (at a) (road a b)) (:goal (and (at a) (road a b))))");
  for (bool mutexes : {true, false}) {
    PlannerOptions o;
    o.mutexes = mutexes;
    PlannerResult r = solve(roads.domain, roads.problem, o);
    EXPECT_EQ(r.outcome, SearchOutcome::PlanFound);
    EXPECT_TRUE(r.goal_already_holds);
    EXPECT_TRUE(r.plan.steps.empty());
    EXPECT_EQ(r.cost, 0);
    EXPECT_TRUE(validate(roads.domain, roads.problem, r.plan).valid);
  }
  PlannerResult moving = solve_with(fixtures::parse_pair(fixtures::kRoadsDomain, fixtures::kRoadsProblem), "lmcut");
  EXPECT_FALSE(moving.goal_already_holds);
}
