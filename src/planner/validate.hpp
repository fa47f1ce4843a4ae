#pragma once
// Checking a plan against the domain and problem it claims to solve, on the PDDL level (so that
// it judges plans from any planner, not only ours): every step is applied in turn; the first
// unknown action, wrong arity, unknown or mistyped object, or false precondition is named.
#include <cstdint>
#include <string>

#include "pddl/ast.hpp"
#include "plan/plan.hpp"

namespace midas::planner {

struct Validation {
  bool valid = false;
  std::int64_t cost = 0;   // under the problem's metric (the length without one)
  int failed_step = -1;    // 0-based index of the first bad step; -1 when the plan is valid or
                           // when every step applied but the goal does not hold
  std::string message;     // what is wrong, or "plan valid"
};

Validation validate(const pddl::Domain& domain, const pddl::Problem& problem, const plan::Plan& plan);

}  // namespace midas::planner
