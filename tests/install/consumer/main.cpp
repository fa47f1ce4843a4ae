// Plans the SAM example through the installed library and prints the plan's length and cost.
#include <iostream>

#include "common/files.hpp"
#include "pddl/parser.hpp"
#include "planner/planner.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer DOMAIN PROBLEM\n";
    return 2;
  }
  auto domain = midas::pddl::parse_domain(midas::read_file(argv[1]), argv[1]);
  auto problem = midas::pddl::parse_problem(domain, midas::read_file(argv[2]), argv[2]);
  auto result = midas::planner::solve(domain, problem, {});
  std::cout << midas::planner::to_string(result.outcome) << ": " << result.plan.steps.size() << " actions, cost "
            << result.cost << "\n";
  return result.outcome == midas::planner::SearchOutcome::PlanFound ? 0 : 1;
}
