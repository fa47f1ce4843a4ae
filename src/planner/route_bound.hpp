#pragma once
// A stronger admissible heuristic where the task has navigation variables: the robot's travel and
// everything else are counted apart, a cost partitioning in which moves keep their costs for the
// travel bound and cost nothing to the inner heuristic.
//
// The travel bound: the places the robot must still reach (fact landmarks, found by chaining back
// from the goal through the preconditions that all possible first achievers share) visited in the
// cheapest order from where it stands, a shortest path through all of them over the distances of
// the move graph (every move counted as usable, so the bound never overestimates). The relaxation
// under LM-cut or h^max lets the robot be everywhere at once; a route through places in order is
// what it misses, and what makes long navigation expensive to search.
//
// The walk also pays for what every drive needs and what is undone at a visit: where all the ways
// to achieve a visit's landmark leave a fact that every move needs false (they delete it, or need
// a fact that never holds with it, h^2, and do not add it), and the walk drives on from there,
// one of that fact's achievers comes between (the arm back in its transport pose). Such an
// enabler is counted by the walk, at its cheapest achiever's cost, when its achievers add nothing
// else; those achievers then cost nothing to the inner heuristic, as moves do.
//
// And likewise on arriving: the drive there leaves every enabler true, so where all the ways to
// achieve a visit's landmark need an enabler false (the arm out of its transport pose to grasp),
// one of its deleters comes between the drive and the visit. Those deleters then cost nothing to
// the inner heuristic, which can lose more than the walk gains: the enablers whose arrivals count
// are chosen by the estimate of the initial state.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/blocked_reach.hpp"
#include "planner/heuristic.hpp"
#include "planner/mutex.hpp"
#include "planner/navigation.hpp"
#include "planner/relaxed.hpp"

namespace midas::planner {

class RouteBound final : public Heuristic {
 public:
  // `inner` names the heuristic for the rest ("lmcut" or "hmax").
  // `mutexes` (may be null) tells which preconditions leave an enabler false.
  RouteBound(const Task& task, Navigation& navigation, const std::string& inner, const Mutexes* mutexes = nullptr);

  Cost evaluate(const Word* state) override;
  // Decides whose arrivals the walk counts by the estimates of `init` (see the top).
  void choose_arrivals(const Word* init);
  // A macro move's state: the fixed part of the state it leaves (the inner estimate), plus the walk through that state's visits from the new place. Every plan from the new state,
  // after the route there, is a plan from the old one, and the route achieves no landmark but
  // places; so the old visits and orderings bind it, except those a place landmark of the moved
  // variable gave (the route may have passed there), and the goal place binds it even where the
  // robot stood on it before.
  bool prepare_moved(const Word* state, Cost fixed) override;
  Cost moved(int variable, int place) override;
  // The inner estimate is the fixed part; evaluate_moved() counts the walk alone.
  Cost fixed_part() const override { return last_fixed_; }
  Cost evaluate_moved(const Word* state, Cost fixed) override;

 private:
  struct Visit {
    int place;
    std::uint64_t after;  // the visits (bits) that come before this one
    bool last;            // a goal place: the walk ends there
    Cost leave = 0;       // the enablers to restore before driving on from here
    Cost arrive = 0;      // the enablers to undo between driving here and the visit's landmark
  };
  struct Enabler;
  static std::vector<Enabler> find_enablers(const Task& task, const Navigation& navigation);
  // Finds the landmarks of `state` and their orderings; false when even the relaxation fails.
  bool find_landmarks(const Word* state);  // remembers the last state's
  bool find_landmarks_anew(const Word* state);
  Cost walk(const Word* state, int variable);
  Cost shortest_tour(int variable, int here, Cost start, const std::vector<Visit>& visits);
  Cost step(int variable, int from, int to, Cost leave, Cost arrive);
  void configure(std::uint64_t arrivals);
  // The enablers of `variable` false in `state`: what the first drive from there costs more.
  Cost enablers_false(int variable, const Word* state) const;
  // The visits of `variable` in the state find_landmarks() last looked at; `after_move`: those
  // that still bind once the variable has moved (see prepare_moved).
  bool collect_visits(const Word* state, int variable, bool after_move, std::vector<Visit>& visits);
  // The walks through `visits` from every place at once, for moved().
  struct Tours {
    std::vector<Visit> visits;
    std::vector<Cost> rest;  // [mask * k + j]: the cheapest way on from visit j with `mask` done
    Cost base = 0;           // the state's estimate without this variable's travel
    Cost start = 0;          // enablers_false of the state
  };
  void prepare_tours(int variable, Tours& tours);

  const Task& task_;
  Navigation& navigation_;
  // Enablers: facts every move of a variable needs, whose achievers add nothing else.
  struct Enabler {
    FactId fact;
    int variable;
    Cost cost;  // its cheapest achiever's
    std::vector<OperatorId> deleters = {};  // what deletes it (and does not add it), in landmark_task_
    Cost arrive_cost = kDeadEnd;            // the cheapest of them
  };
  std::vector<Enabler> enablers_;   // at most 64, each fact once
  std::vector<std::uint64_t> undoes_;  // per operator: the enablers (bits) it leaves false
  std::vector<std::uint64_t> left_false_;  // per landmark: the enablers all its first achievers leave false
  std::vector<std::uint64_t> needs_false_;  // per operator: the enablers false wherever it applies
  std::vector<std::uint64_t> arrive_false_;  // per landmark: the enablers false wherever a first achiever applies
  std::uint64_t arrivals_ = 0;      // the enablers whose arrivals the walk counts
  std::string inner_name_;
  std::unique_ptr<Task> free_moves_;  // the task without the walk's costs, for the inner heuristic
  std::unique_ptr<Heuristic> inner_;
  Task landmark_task_;              // the task with each family of copies as one (route_bound.cpp)
  RelaxedTask r_;                   // of landmark_task_
  BlockedReach reach_;              // the state's exploration, and without each landmark's achievers
  std::vector<int> index_;          // fact -> its index in landmarks_, or -1
  std::vector<int> landmarks_;
  std::vector<FactId> shared_;      // scratch: the preconditions every first achiever shares
  std::vector<std::uint64_t> before_;  // per landmark: the landmarks first achieved before it (bits)
  std::vector<FactId> needs_place_;    // per landmark: the place where it is first achieved, or -1
  std::vector<Visit> visits_;
  std::vector<Cost> tour_;          // scratch for the shortest tour
  std::vector<int> of_landmark_;    // scratch: per visit, its landmark, or -1
  std::vector<Tours> moved_;        // per variable, from prepare_moved
  Cost last_fixed_ = -1;
  std::vector<Word> landmarks_state_;  // the state landmarks_ belong to
  bool landmarks_known_ = false, landmarks_found_ = false;
};

}  // namespace midas::planner
