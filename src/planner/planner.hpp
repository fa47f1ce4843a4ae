#pragma once
// The planner as one call: ground a parsed domain and problem, search with A* and the chosen
// heuristic, and return the plan with the figures of each phase. This is what `midas plan` and a
// robot's own code (find_package(midas), target midas::planner) call.
#include <string>

#include "pddl/ast.hpp"
#include "plan/plan.hpp"
#include "planner/ground.hpp"
#include "planner/heuristic.hpp"
#include "planner/search.hpp"

namespace midas::planner {

struct PlannerOptions {
  std::string heuristic = kDefaultHeuristic;  // a name of heuristics() (heuristic.hpp)
  // h^2 mutexes before search (mutex.hpp): a goal that cannot hold together is proved unsolvable
  // at once, operators that can never apply are dropped.
  bool mutexes = true;
  SearchOptions search;
  SearchLimits limits;
};

struct PlannerResult {
  SearchOutcome outcome = SearchOutcome::Unsolvable;
  plan::Plan plan;                 // when outcome is PlanFound
  Cost cost = 0;
  // When known before search: why the goal can never be reached (an unreachable goal fact and
  // the precondition chain that breaks first, or goal facts that can never hold together).
  std::string unsolvable_reason;
  // PlanFound with an empty plan and cost 0: the goal holds in the initial state already (a
  // robot's mission can say "already done").
  bool goal_already_holds = false;
  double ground_seconds = 0, mutex_seconds = 0, search_seconds = 0;
  std::size_t mutex_pairs = 0;     // pairs of facts proved never to hold together
  int never_applicable = 0;        // operators dropped: their preconditions never hold together
  bool mutexes_computed = false;   // false when the task was too large for h^2 (or not asked)
  int facts = 0, operators = 0;
  int axioms = 0, conditional_effects = 0;  // ground rules of derived predicates, ground when/forall effects
  int symmetric_objects = 0;       // objects in classes of interchangeable objects
  bool route_bound = false;        // the heuristic counts the travel apart (route_bound.hpp)
  GroundStats ground;
  SearchStats search;
};

// Throws InputError for problems only grounding can see (a cost term without a value).
PlannerResult solve(const pddl::Domain& domain, const pddl::Problem& problem, const PlannerOptions& options);

const char* to_string(SearchOutcome outcome);

}  // namespace midas::planner
