#pragma once
// Object symmetries: classes of interchangeable objects, such as the balls of gripper that all
// start in one room and must all reach the other. Every permutation within a class maps the
// problem (init, goal, costs) onto itself, so states that differ only by such a permutation have
// the same optimal cost, and A* needs to search only one state of each such orbit.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "pddl/ast.hpp"
#include "planner/state.hpp"
#include "planner/task.hpp"

namespace midas::planner {

class ObjectSymmetry {
 public:
  ObjectSymmetry(const pddl::Domain& domain, const pddl::Problem& problem, const Task& task);

  // No class has two objects: nothing to gain.
  bool trivial() const { return classes_.empty(); }
  const std::vector<std::vector<int>>& classes() const { return classes_; }

  // Writes into `out` a state of the orbit of `state` (the same one for most states of the orbit)
  // and into `permutation` the object permutation that maps `state` onto it (permutation[o] is the
  // image of object o). Returns false, with `out` a copy of `state`, if an image is not a fact of
  // the task (which only a task pruned asymmetrically could cause).
  bool canonicalize(const Word* state, Word* out, std::vector<int>& permutation);

 private:
  const Task& task_;
  int words_;
  std::vector<std::vector<int>> classes_;  // objects of each class, ascending
  std::vector<int> class_of_;              // per object: its class, or -1
  std::unordered_map<std::uint64_t, std::vector<int>> fact_index_;  // hash of terms -> candidate facts
  std::vector<std::vector<std::int64_t>> signatures_;
  std::vector<int> facts_of_state_, order_, terms_;

  int find_fact(const std::vector<int>& terms) const;
};

}  // namespace midas::planner
