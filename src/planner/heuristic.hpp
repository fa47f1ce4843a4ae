#pragma once
// Admissible heuristics for A*: estimates of the cheapest cost from a state to the goal that
// never overestimate it, so that the first plan A* returns is optimal.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/named_registry.hpp"
#include "planner/state.hpp"
#include "planner/task.hpp"

namespace midas::planner {

inline constexpr Cost kDeadEnd = std::numeric_limits<Cost>::max();

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  // The estimate for `state`, or kDeadEnd when the goal is unreachable from it (even relaxed).
  virtual Cost evaluate(const Word* state) = 0;

  // For macro moves (navigation.hpp). A heuristic that counts the travel apart (route_bound.hpp)
  // splits its estimate into the walk and a fixed part that stays admissible for every state
  // reached from this one by moves: after evaluate(), fixed_part() is that part, or -1 when the
  // heuristic does not split.
  virtual Cost fixed_part() const { return -1; }
  // The estimate of `state`, reached by moves from a state whose fixed part was `fixed`: that part
  // again, with the walk from here (so without evaluating the rest anew).
  virtual Cost evaluate_moved(const Word* state, Cost fixed) {
    (void)fixed;
    return evaluate(state);
  }
  // Estimates for the states that macro moves reach from `state`, whose fixed part is `fixed`:
  // false when the heuristic has none to give (the search then bounds them by h - cost).
  virtual bool prepare_moved(const Word* state, Cost fixed) {
    (void)state, (void)fixed;
    return false;
  }
  // After prepare_moved(): an admissible estimate of that state with `variable` at `place` (a
  // place index), or kDeadEnd when no plan starts there.
  virtual Cost moved(int variable, int place) {
    (void)variable, (void)place;
    return 0;
  }
};

// The registry of heuristics: one row per heuristic, in heuristics.cpp, where each is declared
// with its help. `midas plan` and `midas run` take their --heuristic choices, their refusal of an
// unknown name and their help from it (cli/registry_choice.hpp), so adding a heuristic is its
// class (any file) and one row there. No heuristic takes options of its own yet; one that does
// declares them in its row, with their help.
struct HeuristicKind {
  std::string name;
  std::string help;          // one line for --help and the manual: what it counts
  bool under_route_bound;    // may serve as the inner heuristic of the travel bound (route_bound.hpp)
  std::unique_ptr<Heuristic> (*make)(const Task& task);
};

// Every heuristic, the default (kDefaultHeuristic) first.
const NamedRegistry<HeuristicKind>& heuristics();
inline constexpr const char* kDefaultHeuristic = "lmcut";
// Throws std::invalid_argument ("unknown heuristic 'x'; known: ...") for a name not registered.
std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const Task& task);

}  // namespace midas::planner
