// `midas validate DOMAIN PROBLEM PLAN`: does the plan reach the goal, and at what cost?
#include <iostream>

#include "cli/command.hpp"
#include "cli/pddl_input.hpp"
#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "planner/validate.hpp"

namespace midas::cli {
namespace {

struct ValidateArgs {
  std::string domain, problem, plan;
  bool quiet = false;
};

int run(const ValidateArgs& a) {
  PddlInput in = load_pddl(a.domain, a.problem, a.quiet);
  plan::Plan plan;
  try {
    plan = plan::read_plan(read_file(a.plan), a.plan);
  } catch (const InputError& e) {
    report_input_error(e);
  }
  planner::Validation v = planner::validate(in.domain, in.problem, plan);
  if (v.valid) {
    std::cout << "plan valid: " << plan.steps.size() << " actions, cost " << v.cost << "\n";
    return kOk;
  }
  std::cout << "plan invalid: " << v.message << "\n";
  return kFailure;
}

const Registrar reg{{"validate", "Check that a plan solves a PDDL problem",
                     [](CLI::App& app) {
                       auto a = std::make_shared<ValidateArgs>();
                       app.description(
                           "Apply PLAN step by step to PROBLEM: either confirm that the goal holds (and the cost) or\n"
                           "name the first step whose precondition fails and which fact.\n"
                           "Exit status: 0 valid, 1 invalid, 2 input error.");
                       app.add_option("domain", a->domain, "PDDL domain file")->required();
                       app.add_option("problem", a->problem, "PDDL problem file")->required();
                       app.add_option("plan", a->plan, "plan file in any format `midas plan` writes")->required();
                       app.add_flag("-q,--quiet", a->quiet, "no warnings on stderr");
                       return Runner([a] { return run(*a); });
                     },
                     20}};

}  // namespace
}  // namespace midas::cli
