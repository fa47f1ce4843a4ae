#pragma once
// Relaxed reachability from a state, and then the same with the operators that add one fact left
// out, for many facts in turn (the route bound's back-chaining asks this once per landmark).
//
// The second answer is repaired from the first instead of explored anew. The whole exploration
// records what first reached each fact (its support). A fact whose support chain does not pass
// through the blocked fact, nor through an operator that adds it, stays reachable without them;
// only the others (the lost facts) can change, and they are explored again from the rest, which
// gives exactly the facts reachable without the blocked operators: the rest is reachable, and a
// fixpoint grown from reachable facts reaches all that the blocked exploration reaches and no more.
// The exploration is breadth-first, which keeps support chains short and so the lost sets small.
// The repair is lazy: a fact asked about whose support chain avoids the blocked operators, or that
// an unblocked operator reaches from such facts, is reached without them, so the lost facts are
// only worked out when a fact asked about may be one.
#include <vector>

#include "planner/relaxed.hpp"
#include "planner/state.hpp"

namespace midas::planner {

class BlockedReach {
 public:
  // `task_facts`: the facts a state's bits stand for (the relaxed task's facts before truth).
  BlockedReach(const RelaxedTask& r, int task_facts);

  // The relaxed exploration of `state` with every operator.
  void explore(const Word* state);
  // After explore(): the exploration of the same state without the operators that add `fact`.
  void block(int fact);
  // Reached in the last exploration asked for (explore, or the last block since).
  bool reached(int f) {
    if (!reached_[f]) return false;
    return repaired_ ? !lost_[f] : reached_without_repair(f);
  }

 private:
  bool fired(int o) const { return unsatisfied_[o] == 0; }
  void unblock();
  bool reached_without_repair(int f);  // repairs when it cannot tell
  void mark(int o, char bit) {
    if (!mark_[o]) touched_.push_back(o);
    mark_[o] |= bit;
  }
  bool depends(int f);
  void repair();

  static constexpr char kBlocked = 1, kCut = 2, kCandidate = 4;
  struct Frame {  // of depends()
    int fact;
    int next;     // the index in pre of the support's next precondition to look at, or -1
  };
  struct Link {  // an entry of a per-fact list of operators
    int op;
    int next;    // the next entry of the same fact, or -1
  };

  const RelaxedTask& r_;
  int task_facts_;
  std::vector<int> pre_count_;        // per operator: its preconditions, the counters' start
  // The whole exploration.
  std::vector<char> reached_;
  std::vector<int> support_;          // per reached fact: the operator that first reached it, or -1
  std::vector<int> unsatisfied_;      // 0: the operator fired
  std::vector<int> order_;            // the facts in the order reached
  std::vector<int> support_begin_, support_end_;  // per fired operator: the facts it first reached, in order_
  // Per fact: the fired operators with it as a precondition that first reached something.
  std::vector<int> first_dependent_;  // the fact's first entry in dependents_, or -1
  std::vector<Link> dependents_;
  // The blocked one, undone by the next block().
  int blocked_ = -1;
  bool repaired_ = true;              // lost_ is complete (else only depends() answers)
  unsigned stamp_ = 0;                // per block(): seen_ equal to it marks depends_ as known
  std::vector<unsigned> seen_;
  std::vector<char> depends_;         // per fact: its support chain has a blocked operator
  std::vector<Frame> frames_;
  std::vector<char> lost_, mark_;     // per fact: lost; per operator: kBlocked | kCut | kCandidate
  // Per lost fact: the candidate operators waiting for it to come back.
  std::vector<int> first_waiter_;
  std::vector<Link> waiters_;
  std::vector<int> waiting_at_;       // per waiting operator: the index in pre of what it waits for
  std::vector<int> lost_list_, touched_, regained_;
};

}  // namespace midas::planner
