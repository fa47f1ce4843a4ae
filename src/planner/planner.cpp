#include "planner/planner.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include "planner/adl.hpp"
#include "planner/mutex.hpp"
#include "planner/navigation.hpp"
#include "planner/route_bound.hpp"
#include "planner/symmetry.hpp"

namespace midas::planner {

const char* to_string(SearchOutcome outcome) {
  switch (outcome) {
    case SearchOutcome::PlanFound: return "plan found";
    case SearchOutcome::Unsolvable: return "proved unsolvable";
    case SearchOutcome::TimeLimit: return "time limit reached";
    case SearchOutcome::MemoryLimit: return "memory limit reached";
  }
  return "?";
}

PlannerResult solve(const pddl::Domain& domain, const pddl::Problem& problem, const PlannerOptions& options) {
  using Clock = std::chrono::steady_clock;
  PlannerResult result;
  auto t0 = Clock::now();
  Task task = ground(domain, problem, &result.ground);
  result.ground_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  // Conditional effects and derived predicates: h^2, navigation and symmetry reason about STRIPS
  // operators only, so they are left out; stubborn sets over-approximate (docs/planner.md, "ADL").
  const bool adl = task.is_adl();
  SearchOptions search_options = options.search;
  if (adl) search_options.navigation = false;
  // Symmetry reads the domain and problem as written, where quantifiers range over whole types
  // (so permuting objects of a type maps them onto themselves); an ADL goal may name objects
  // anywhere in its formula, which the check does not read.
  if (problem.has_adl_goal) search_options.symmetry = false;
  std::optional<Mutexes> mutexes;  // kept for the route bound
  if (options.mutexes && !adl && !task.trivially_unsolvable) {
    auto t1 = Clock::now();
    if ((mutexes = Mutexes::compute(task))) {
      result.mutexes_computed = true;
      result.mutex_pairs = mutexes->mutex_pairs();
      if (auto pair = mutexes->goal_mutex(task)) {
        task.trivially_unsolvable = true;
        task.unsolvable_reason = "the goal " + mutexes->explain(task, pair->first, pair->second);
      } else {
        // Never applicable: no plan has them, and the relaxed heuristics no longer count them.
        std::vector<OperatorId> never = mutexes->never_applicable(task);
        result.never_applicable = static_cast<int>(never.size());
        for (auto it = never.rbegin(); it != never.rend(); ++it) task.operators.erase(task.operators.begin() + *it);
      }
    }
    result.mutex_seconds = std::chrono::duration<double>(Clock::now() - t1).count();
  }
  result.facts = task.num_facts();
  result.operators = static_cast<int>(task.operators.size());
  result.axioms = static_cast<int>(task.axioms.size());
  for (const auto& op : task.operators) result.conditional_effects += static_cast<int>(op.conditional.size());
  result.unsolvable_reason = task.unsolvable_reason;
  if (task.trivially_unsolvable) {
    result.outcome = SearchOutcome::Unsolvable;
    return result;
  }
  {
    std::vector<char> holds(static_cast<std::size_t>(task.num_facts()), 0);
    for (FactId f : task.init) holds[f] = 1;
    bool done = std::all_of(task.goal.begin(), task.goal.end(), [&](FactId f) { return holds[f]; }) &&
                std::none_of(task.goal_neg.begin(), task.goal_neg.end(), [&](FactId f) { return holds[f]; });
    if (done) {
      result.outcome = SearchOutcome::PlanFound;
      result.goal_already_holds = true;
      return result;
    }
  }

  std::unique_ptr<Navigation> navigation;
  if (search_options.navigation) {
    navigation = std::make_unique<Navigation>(task);
    if (navigation->empty()) navigation.reset();
  }
  std::unique_ptr<Heuristic> heuristic = make_heuristic(options.heuristic, task);
  // Blind search stays blind; the others may count the robot's travel apart (route_bound.hpp).
  // That pays where the places to visit are landmarks, as for one robot; where several vehicles
  // could serve, moves that cost nothing to the inner heuristic and visits that nobody must make
  // give less. Whichever says more of the initial state is kept.
  if (navigation && heuristics().at(options.heuristic).under_route_bound) {
    auto route = std::make_unique<RouteBound>(task, *navigation, options.heuristic, mutexes ? &*mutexes : nullptr);
    std::vector<Word> init(static_cast<std::size_t>((task.num_facts() + 63) / 64), 0);
    for (FactId f : task.init) set(init.data(), f);
    route->choose_arrivals(init.data());
    if (route->evaluate(init.data()) >= heuristic->evaluate(init.data())) {
      heuristic = std::move(route);
      result.route_bound = true;
    }
  }
  SearchLimits limits = options.limits;
  if (limits.time_seconds > 0) {
    limits.time_seconds -= result.ground_seconds + result.mutex_seconds;
    if (limits.time_seconds <= 0) {
      result.outcome = SearchOutcome::TimeLimit;
      return result;
    }
  }
  std::unique_ptr<ObjectSymmetry> symmetry;
  if (search_options.symmetry) {
    symmetry = std::make_unique<ObjectSymmetry>(domain, problem, task);
    for (const auto& c : symmetry->classes()) result.symmetric_objects += static_cast<int>(c.size());
    if (symmetry->trivial()) symmetry.reset();
  }
  SearchResult found = astar(task, *heuristic, limits, search_options, symmetry.get(), navigation.get());
  result.outcome = found.outcome;
  result.search = found.stats;
  result.search_seconds = found.stats.seconds;
  if (found.outcome == SearchOutcome::PlanFound) {
    result.cost = found.cost;
    for (OperatorId o : found.plan) {
      const Operator& op = task.operators[o];
      plan::PlanStep step;
      step.action = op.action;
      step.args = op.args;
      step.cost = op.cost;
      step.duration = static_cast<double>(op.cost);
      result.plan.steps.push_back(std::move(step));
    }
    plan::schedule_sequentially(result.plan);
  }
  return result;
}

}  // namespace midas::planner
