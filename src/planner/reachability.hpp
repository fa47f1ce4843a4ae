#pragma once
// Relaxed reachability (deletes ignored) from a set of facts, with trial additions that are undone:
// "could the goal still be reached if these facts held as well?" A "no" is a proof that no real
// state below that set reaches the goal, since the relaxation only makes the task easier.
#include <vector>

#include "planner/relaxed.hpp"
#include "planner/state.hpp"
#include "planner/task.hpp"

namespace midas::planner {

class RelaxedReachability {
 public:
  explicit RelaxedReachability(const Task& task);

  // Starts over from the facts of `state` and those marked in `also` (one entry per task fact),
  // without the facts in `removed`.
  void reset(const Word* state, const std::vector<char>& also, const std::vector<FactId>& removed);
  bool goal_reached() const { return reached_[r_.goal] != 0; }
  // Whether the goal is reached once `facts` hold too; the state of the probe is left as it was.
  // With `removed` (those of reset()), also yes as soon as all of them are reached again: the
  // exploration then covers the state's own, so where that reaches the goal this one does (and
  // where it does not, a yes costs a target, never a plan).
  bool goal_reached_with(const std::vector<FactId>& facts, const std::vector<FactId>* removed = nullptr);
  // The preconditions counted down so far, in all explorations and trials: the work done. One
  // whole exploration counts at most exploration_size().
  std::size_t work() const { return work_; }
  std::size_t exploration_size() const { return r_.pre.size(); }

 private:
  void reach(int f, bool trial);
  void propagate(bool trial);

  RelaxedTask r_;
  int task_facts_;
  std::vector<char> reached_, excluded_;
  std::vector<int> unsatisfied_;
  std::vector<int> queue_, reached_log_, decremented_log_;
  std::size_t work_ = 0;
  std::vector<char> wanted_;  // per fact: a removed fact not reached yet, in a trial
  int wanted_left_ = 0;
};

}  // namespace midas::planner
