#pragma once
// The planner as one call: ground a parsed domain and problem, search with A* and the chosen
// heuristic, and return the plan with the figures of each phase. This is what `midas plan` and a
// robot's own code (find_package(midas), target midas::planner) call.
#include <string>

#include "pddl/ast.hpp"
#include "plan/plan.hpp"
#include "planner/ground.hpp"
#include "planner/search.hpp"

namespace midas::planner {

struct PlannerOptions {
  std::string heuristic = "lmcut";
  SearchOptions search;
  SearchLimits limits;
};

struct PlannerResult {
  SearchOutcome outcome = SearchOutcome::Unsolvable;
  plan::Plan plan;                 // when outcome is PlanFound
  Cost cost = 0;
  std::string unsolvable_reason;   // when known before search
  // PlanFound with an empty plan and cost 0: the goal holds in the initial state already (a
  // robot's mission can say "already done").
  bool goal_already_holds = false;
  double ground_seconds = 0, search_seconds = 0;
  int facts = 0, operators = 0;
  int symmetric_objects = 0;       // objects in classes of interchangeable objects
  bool route_bound = false;        // the heuristic counts the travel apart (route_bound.hpp)
  GroundStats ground;
  SearchStats search;
};

// Throws InputError for problems only grounding can see (a cost term without a value).
PlannerResult solve(const pddl::Domain& domain, const pddl::Problem& problem, const PlannerOptions& options);

const char* to_string(SearchOutcome outcome);

}  // namespace midas::planner
