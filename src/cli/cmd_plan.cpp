// `midas plan DOMAIN PROBLEM`: an optimal plan, or a proof that none exists, or a limit reached.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/pddl_input.hpp"
#include "cli/registry_choice.hpp"
#include "plan/plan_io.hpp"
#include "planner/heuristic.hpp"
#include "planner/planner.hpp"

namespace midas::cli {
namespace {

struct PlanArgs {
  std::string domain, problem, heuristic = planner::kDefaultHeuristic, format = "table", output;
  double time_limit = 0;
  double memory_limit_mb = 0;
  std::string pruning = "stubborn";
  std::string symmetry = "objects";
  std::string navigation = "compress";
  std::string mutexes = "h2";
  bool quiet = false;
};

// The process's peak resident size. VmHWM, unlike getrusage's ru_maxrss, starts afresh at exec and
// so does not count the memory of the process that started us.
double peak_memory_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

int status_of(planner::SearchOutcome o) {
  switch (o) {
    case planner::SearchOutcome::PlanFound: return kOk;
    case planner::SearchOutcome::Unsolvable: return kUnsolvable;
    default: return kLimitReached;
  }
}

nlohmann::json statistics(const PddlInput& in, const planner::PlannerResult& r) {
  return {{"parse_seconds", in.parse_seconds},
          {"ground_seconds", r.ground_seconds},
          {"mutex_seconds", r.mutex_seconds},
          {"mutex_pairs", r.mutex_pairs},
          {"never_applicable_operators", r.never_applicable},
          {"search_seconds", r.search_seconds},
          {"facts", r.facts},
          {"operators", r.operators},
          {"axioms", r.axioms},
          {"conditional_effects", r.conditional_effects},
          {"expanded", r.search.expanded},
          {"generated", r.search.generated},
          {"evaluated", r.search.evaluated},
          {"pruned", r.search.pruned},
          {"symmetric_objects", r.symmetric_objects},
          {"navigation_variables", r.search.navigation_variables},
          {"macro_moves", r.search.macro_moves},
          {"walk_only_evaluations", r.search.walks_only},
          {"route_bound", r.route_bound},
          {"initial_h", r.search.initial_h},
          {"peak_memory_mb", peak_memory_mb()}};
}

int run(const PlanArgs& a) {
  PddlInput in = load_pddl(a.domain, a.problem, a.quiet);
  plan::PlanFormat format = plan::parse_plan_format(a.format);
  planner::PlannerOptions options;
  options.heuristic = a.heuristic;
  options.search.stubborn_sets = a.pruning == "stubborn";
  options.search.symmetry = a.symmetry == "objects";
  options.search.navigation = a.navigation == "compress";
  options.mutexes = a.mutexes == "h2";
  options.limits.time_seconds = a.time_limit;
  options.limits.memory_bytes = static_cast<std::size_t>(a.memory_limit_mb * 1024 * 1024);
  planner::PlannerResult r;
  try {
    r = planner::solve(in.domain, in.problem, options);
  } catch (const InputError& e) {
    report_input_error(e);
  }
  const char* outcome = planner::to_string(r.outcome);
  bool found = r.outcome == planner::SearchOutcome::PlanFound;
  if (format == plan::PlanFormat::Json) {
    nlohmann::json doc = found ? nlohmann::json::parse(plan::write_plan(r.plan, format)) : nlohmann::json::object();
    doc["status"] = outcome;
    doc["statistics"] = statistics(in, r);
    if (!r.unsolvable_reason.empty()) doc["reason"] = r.unsolvable_reason;
    if (r.goal_already_holds) doc["goal_already_holds"] = true;
    if (found || a.output.empty()) emit(a.output, doc.dump(2) + "\n");
  } else if (found) {
    emit(a.output, plan::write_plan(r.plan, format));
  }
  if (!a.quiet) {
    std::fprintf(stderr, "midas plan: %s", outcome);
    if (found) std::fprintf(stderr, ": %zu actions, cost %lld", r.plan.steps.size(), static_cast<long long>(r.cost));
    if (!r.unsolvable_reason.empty()) std::fprintf(stderr, " (%s)", r.unsolvable_reason.c_str());
    if (r.goal_already_holds) std::fprintf(stderr, " (the goal already holds: nothing to do)");
    std::fprintf(stderr,
                 "\n  parse %.3f s, ground %.3f s, mutexes %.3f s, search %.3f s; %d facts, %d operators\n"
                 "  %s: initial h %lld; expanded %zu, generated %zu, evaluated %zu states; peak memory %.1f MB\n",
                 in.parse_seconds, r.ground_seconds, r.mutex_seconds, r.search_seconds, r.facts, r.operators,
                 a.heuristic.c_str(),
                 static_cast<long long>(r.search.initial_h), r.search.expanded, r.search.generated,
                 r.search.evaluated, peak_memory_mb());
    if (r.axioms > 0 || r.conditional_effects > 0)
      std::fprintf(stderr, "  ADL: %d axioms, %d conditional effects\n", r.axioms, r.conditional_effects);
    if (r.search.navigation_variables > 0)
      std::fprintf(stderr, "  navigation: %d variable(s) compressed, %zu macro moves generated%s\n",
                   r.search.navigation_variables, r.search.macro_moves, r.route_bound ? ", route bound" : "");
  }
  return status_of(r.outcome);
}

const Registrar reg{{"plan", "Find an optimal plan for a PDDL domain and problem",
                     [](CLI::App& app) {
                       auto a = std::make_shared<PlanArgs>();
                       app.description(
                           "Find an optimal plan (A* with an admissible heuristic) for a PDDL domain and problem.\n"
                           "Exit status: 0 plan found, 2 input error, 3 proved unsolvable, 4 limit reached.");
                       app.add_option("domain", a->domain, "PDDL domain file")->required();
                       app.add_option("problem", a->problem, "PDDL problem file")->required();
                       add_registry_option(app, "--heuristic", a->heuristic, planner::heuristics());
                       app.add_option("--pruning", a->pruning,
                                      "stubborn (partial-order reduction, default) or none; plans stay optimal")
                           ->check(CLI::IsMember({"stubborn", "none"}));
                       app.add_option("--symmetry", a->symmetry,
                                      "objects (search one state per orbit of interchangeable objects, default) or none")
                           ->check(CLI::IsMember({"objects", "none"}));
                       app.add_option("--navigation", a->navigation,
                                      "compress (drive straight to where something can happen next, default) or "
                                      "none; plans stay optimal")
                           ->check(CLI::IsMember({"compress", "none"}));
                       app.add_option("--mutexes", a->mutexes,
                                      "h2 (prove goals that cannot hold together unsolvable before searching, and drop "
                                      "operators that can never apply; default) or none")
                           ->check(CLI::IsMember({"h2", "none"}));
                       app.add_option("--format", a->format, "table (the seed's Table 2, default), ipc or json")
                           ->check(CLI::IsMember({"table", "ipc", "json"}));
                       app.add_option("-o,--output", a->output, "write the plan to FILE (atomically) instead of stdout");
                       app.add_option("--time-limit", a->time_limit, "give up after SECONDS (default: none)")
                           ->check(CLI::PositiveNumber);
                       app.add_option("--memory-limit", a->memory_limit_mb, "give up beyond MB of memory (default: none)")
                           ->check(CLI::PositiveNumber);
                       app.add_flag("-q,--quiet", a->quiet, "no statistics or warnings on stderr");
                       return Runner([a] { return run(*a); });
                     },
                     10}};

}  // namespace
}  // namespace midas::cli
