#include "plan/plan.hpp"

namespace midas::plan {

std::string PlanStep::ground_name() const {
  std::string name = action;
  for (const auto& a : args) name += " " + a;
  return name;
}

std::int64_t Plan::cost() const {
  std::int64_t total = 0;
  for (const auto& s : steps) total += s.cost;
  return total;
}

void schedule_sequentially(Plan& plan) {
  double t = 0;
  for (auto& s : plan.steps) {
    s.start = t;
    t += s.duration;
  }
}

}  // namespace midas::plan
