#include "planner/reachability.hpp"

#include <algorithm>

namespace midas::planner {

RelaxedReachability::RelaxedReachability(const Task& task)
    : r_(task), task_facts_(task.num_facts()), reached_(r_.num_facts, 0), excluded_(r_.num_facts, 0),
      unsatisfied_(r_.num_operators(), 0), wanted_(r_.num_facts, 0) {}

void RelaxedReachability::reach(int f, bool trial) {
  if (reached_[f]) return;
  reached_[f] = 1;
  if (trial) reached_log_.push_back(f);
  if (wanted_[f]) --wanted_left_;
  queue_.push_back(f);
}

// A trial stops as soon as the goal is reached (it is undone anyway); the facts still queued then
// were logged as reached, and their operators were not touched.
void RelaxedReachability::propagate(bool trial) {
  while (!queue_.empty()) {
    int f = queue_.back();
    queue_.pop_back();
    for (int i = r_.pre_of_begin[f]; i < r_.pre_of_begin[f + 1]; ++i) {
      int o = r_.pre_of[i];
      if (trial) decremented_log_.push_back(o);
      ++work_;
      if (--unsatisfied_[o] != 0) continue;
      for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j], trial);
      if (trial && (reached_[r_.goal] || wanted_left_ == 0)) {
        queue_.clear();
        return;
      }
    }
  }
}

void RelaxedReachability::reset(const Word* state, const std::vector<char>& also, const std::vector<FactId>& removed) {
  std::fill(reached_.begin(), reached_.end(), 0);
  for (int o = 0; o < r_.num_operators(); ++o) unsatisfied_[o] = r_.pre_begin[o + 1] - r_.pre_begin[o];
  for (FactId f : removed) excluded_[f] = 1;
  queue_.clear();
  for (FactId f = 0; f < task_facts_; ++f)
    if (!excluded_[f] && (also[f] || test(state, f))) reach(f, false);
  for (FactId f : removed) excluded_[f] = 0;
  reach(r_.truth, false);
  propagate(false);
}

bool RelaxedReachability::goal_reached_with(const std::vector<FactId>& facts, const std::vector<FactId>* removed) {
  if (goal_reached()) return true;
  reached_log_.clear();
  decremented_log_.clear();
  wanted_left_ = -1;  // never 0 without `removed`
  if (removed) {
    wanted_left_ = 0;
    for (FactId f : *removed)
      if (!reached_[f] && !wanted_[f]) wanted_[f] = 1, ++wanted_left_;
    if (wanted_left_ == 0) return true;
  }
  for (FactId f : facts) reach(f, true);
  propagate(true);
  bool reached = goal_reached() || wanted_left_ == 0;
  if (removed)
    for (FactId f : *removed) wanted_[f] = 0;
  for (int f : reached_log_) reached_[f] = 0;
  for (int o : decremented_log_) ++unsatisfied_[o];
  return reached;
}

}  // namespace midas::planner
