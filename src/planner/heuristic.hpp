#pragma once
// Admissible heuristics for A*: estimates of the cheapest cost from a state to the goal that
// never overestimate it, so that the first plan A* returns is optimal.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/state.hpp"
#include "planner/task.hpp"

namespace midas::planner {

inline constexpr Cost kDeadEnd = std::numeric_limits<Cost>::max();

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  // The estimate for `state`, or kDeadEnd when the goal is unreachable from it (even relaxed).
  virtual Cost evaluate(const Word* state) = 0;
};

// "blind", "hmax" or "lmcut"; throws std::invalid_argument for another name.
std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const Task& task);
const std::vector<std::string>& heuristic_names();

}  // namespace midas::planner
