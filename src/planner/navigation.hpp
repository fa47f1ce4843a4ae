#pragma once
// Navigation compression: long drives made cheap for A* without losing optimality.
//
// A navigation variable is a group of facts of which exactly one holds (the robot's place), changed
// only by "moves": operators whose one effect replaces the place they need by another. Instead of
// searching through every place along a drive, the search jumps from a state straight to the places
// where something else could happen next (macro moves along the cheapest route). The targets of a
// state s are the places needed by an operator (or the goal) whose other preconditions could be made
// true from s by operators that do not need a place — a relaxed reachability test.
//
// Why plans stay optimal: take an optimal plan and a maximal run of moves in it, followed by a block
// of other operators. If the block holds an operator that needs a place, the run ends at that place,
// and that operator's other preconditions were reached from the run's start by place-free operators:
// a target. If the block needs no place and more moves follow, the block can go before the run (its
// operators need no place, and the moves do not touch what they need) and the two runs merge — this
// needs every move to ask the same of the facts that place-free operators change, which detection
// checks (otherwise the variable is not compressed). A final run that no goal needs is dropped.
// Each run can so be replaced by one macro move to a target at no more cost.
//
// An operator that needs a place but has a copy at every place, the same but for that place (the
// arm facing a scene that lies at every waypoint), counts as place-free: in a block moved before
// the run, its copy at the run's start does what it did at the run's end. Without this, every
// place would be a target of every state.
#include <cstdint>
#include <vector>

#include "planner/heuristic.hpp"
#include "planner/reachability.hpp"
#include "planner/state.hpp"
#include "planner/task.hpp"

namespace midas::planner {

struct MacroMove {
  int variable = 0;     // which navigation variable
  FactId from = -1, to = -1;
  Cost cost = 0;        // the cheapest route's cost
};

class Navigation {
 public:
  explicit Navigation(const Task& task);

  bool empty() const { return variables_.empty(); }
  int variables() const { return static_cast<int>(variables_.size()); }
  int places(int variable) const { return static_cast<int>(variables_[variable].places.size()); }
  // A move of a navigation variable: the search replaces these by macro moves.
  bool is_move(OperatorId o) const { return move_of_[o] >= 0; }
  // The operators of `variable` that are the same at every place but for the place: per family,
  // its operator at each place index.
  const std::vector<std::vector<OperatorId>>& families(int variable) const { return variables_[variable].everywhere; }
  // The variable whose move `o` is, or -1.
  int move_variable(OperatorId o) const { return move_of_[o]; }
  // The variable a fact is a place of, or -1, and its index among the variable's places.
  int variable_of(FactId f) const { return variable_of_[f]; }
  int place_of(FactId f) const { return place_of_[f]; }
  // Where variable `v` is in `state` (a place index), or -1.
  int current_place(int v, const Word* state) const;
  // The cheapest route between two places with every move usable: no state has a cheaper one.
  Cost static_distance(int variable, int from, int to);

  // Appends the macro moves of `state` to the variables' target places.
  void macros(const Word* state, std::vector<MacroMove>& out);
  // The moves of `macro` from `state`, cheapest first found; empty when the route is gone.
  std::vector<OperatorId> route(const Word* state, const MacroMove& macro);

 private:
  struct Edge {
    int to;          // place index
    OperatorId op;
  };
  // An operator (or the goal, op -1) that needs a place: what else it needs, and what it does.
  struct Need {
    int place;
    OperatorId op;
    int removed;                   // index into removed_sets_: the operator's deletions
    int facts_begin, facts_end;    // its other positive preconditions, in need_facts
    int trial_begin, trial_end;    // its additions and the place, in trial_facts
  };
  struct Variable {
    std::vector<FactId> places;                 // place index -> fact
    std::vector<int> edges_begin;               // per place, into edges
    std::vector<Edge> edges;
    std::vector<OperatorId> place_free;         // operators that need no place of this variable
    // Families of operators that are the same at every place but for the place they need: per
    // family, its operator at each place. They count as place-free.
    std::vector<std::vector<OperatorId>> everywhere;
    std::vector<Need> needs;                    // grouped by `removed`
    std::vector<FactId> need_facts, trial_facts;
    std::vector<std::vector<Cost>> static_rows;  // static_distance, per source place, filled on demand
  };

  bool enabled(const Word* state, const Operator& move, FactId from) const;
  // From `state`, where the variable stands at place `here`.
  void reachable_without_moving(const Variable& v, const Word* state, int here);
  void dijkstra(const Variable& v, const Word* state, int source);
  template <typename Usable>
  void cheapest_routes(const Variable& v, int source, Usable usable, Cost* distance, int* via) const;

  const Task& task_;
  std::vector<Variable> variables_;
  std::vector<int> move_of_;     // operator -> variable, or -1
  std::vector<int> place_of_;    // fact -> place index in its variable, or -1
  std::vector<int> variable_of_;  // fact -> its variable, or -1
  std::vector<std::vector<FactId>> removed_sets_;
  // Whether the goal stays reachable after a place's operator: places where it does not are no target.
  RelaxedReachability probe_;
  // Scratch space for one state.
  std::vector<char> reached_;
  std::vector<char> not_fired_;  // per place-free operator, in reachable_without_moving
  std::vector<OperatorId> free_here_;  // the place-free operators, and each family's at the place
  std::vector<Cost> distance_;
  std::vector<int> via_;         // place -> edge index that reached it
  std::vector<char> target_;
  std::vector<FactId> trial_;
};

}  // namespace midas::planner
