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
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/blocked_reach.hpp"
#include "planner/heuristic.hpp"
#include "planner/navigation.hpp"
#include "planner/relaxed.hpp"

namespace midas::planner {

class RouteBound final : public Heuristic {
 public:
  // `inner` names the heuristic for the rest ("lmcut" or "hmax").
  RouteBound(const Task& task, Navigation& navigation, const std::string& inner);

  Cost evaluate(const Word* state) override;

 private:
  struct Visit {
    int place;
    std::uint64_t after;  // the visits (bits) that come before this one
    bool last;            // a goal place: the walk ends there
  };
  // Finds the landmarks of `state` and their orderings; false when even the relaxation fails.
  bool find_landmarks(const Word* state);
  Cost shortest_tour(int variable, int here, const std::vector<Visit>& visits);

  const Task& task_;
  Navigation& navigation_;
  Task free_moves_;                 // the task with moves at no cost, for the inner heuristic
  std::unique_ptr<Heuristic> inner_;
  RelaxedTask r_;
  BlockedReach reach_;              // the state's exploration, and without each landmark's achievers
  std::vector<int> index_;          // fact -> its index in landmarks_, or -1
  std::vector<int> landmarks_;
  std::vector<FactId> shared_;      // scratch: the preconditions every first achiever shares
  std::vector<std::uint64_t> before_;  // per landmark: the landmarks first achieved before it (bits)
  std::vector<FactId> needs_place_;    // per landmark: the place where it is first achieved, or -1
  std::vector<Visit> visits_;
  std::vector<Cost> tour_;          // scratch for the shortest tour
};

}  // namespace midas::planner
