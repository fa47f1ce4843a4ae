#pragma once
// A* search with an admissible heuristic: the first goal state it expands is reached by a
// cheapest plan. States whose cost improves after expansion are reopened, since LM-cut is
// admissible but not consistent.
#include <cstddef>
#include <vector>

#include "planner/heuristic.hpp"
#include "planner/task.hpp"

namespace midas::planner {

class ObjectSymmetry;

struct SearchOptions {
  bool stubborn_sets = true;  // partial-order reduction; keeps plans optimal
  bool symmetry = true;       // search one state per orbit of object symmetries
};

struct SearchLimits {
  double time_seconds = 0;          // wall-clock seconds; 0: no limit
  std::size_t memory_bytes = 0;     // 0: no limit; checked against the process's resident size
};

enum class SearchOutcome { PlanFound, Unsolvable, TimeLimit, MemoryLimit };

struct SearchStats {
  std::size_t expanded = 0, generated = 0, evaluated = 0, reopened = 0, dead_ends = 0;
  std::size_t pruned = 0;  // applicable operators skipped by partial-order reduction
  Cost initial_h = 0;
  double seconds = 0;
};

struct SearchResult {
  SearchOutcome outcome = SearchOutcome::Unsolvable;
  std::vector<OperatorId> plan;
  Cost cost = 0;
  SearchStats stats;
};

// With `symmetry`, states are stored in their canonical form and the plan is mapped back onto the
// real objects at the end.
SearchResult astar(const Task& task, Heuristic& h, const SearchLimits& limits, const SearchOptions& options = {},
                   ObjectSymmetry* symmetry = nullptr);

}  // namespace midas::planner
