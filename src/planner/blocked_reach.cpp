#include "planner/blocked_reach.hpp"

#include <algorithm>
#include <bit>

namespace midas::planner {

BlockedReach::BlockedReach(const RelaxedTask& r, int task_facts)
    : r_(r),
      task_facts_(task_facts),
      pre_count_(r.num_operators()),
      reached_(r.num_facts, 0),
      support_(r.num_facts, -1),
      unsatisfied_(r.num_operators(), 0),
      support_begin_(r.num_operators(), 0),
      support_end_(r.num_operators(), 0),
      first_dependent_(r.num_facts, -1),
      seen_(r.num_facts, 0),
      depends_(r.num_facts, 0),
      lost_(r.num_facts, 0),
      mark_(r.num_operators(), 0),
      first_waiter_(r.num_facts, -1),
      waiting_at_(r.num_operators(), 0) {
  for (int o = 0; o < r.num_operators(); ++o) pre_count_[o] = r.pre_begin[o + 1] - r.pre_begin[o];
  order_.reserve(r.num_facts);
}

void BlockedReach::explore(const Word* state) {
  unblock();
  std::fill(reached_.begin(), reached_.end(), 0);
  std::fill(first_dependent_.begin(), first_dependent_.end(), -1);
  std::copy(pre_count_.begin(), pre_count_.end(), unsatisfied_.begin());
  order_.clear();
  dependents_.clear();
  auto reach = [&](int f, int by) {
    if (!reached_[f]) reached_[f] = 1, support_[f] = by, order_.push_back(f);
  };
  reach(r_.truth, -1);
  // The state's true facts, word by word.
  const int words = (task_facts_ + 63) / 64;
  for (int w = 0; w < words; ++w)
    for (Word bits = state[w]; bits != 0; bits &= bits - 1) {
      int f = w * 64 + std::countr_zero(bits);
      if (f < task_facts_) reach(f, -1);
    }
  for (std::size_t next = 0; next < order_.size(); ++next) {
    int f = order_[next];
    for (int i = r_.pre_of_begin[f]; i < r_.pre_of_begin[f + 1]; ++i) {
      int o = r_.pre_of[i];
      if (--unsatisfied_[o] != 0) continue;
      support_begin_[o] = static_cast<int>(order_.size());
      for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j], o);
      support_end_[o] = static_cast<int>(order_.size());
      if (support_begin_[o] == support_end_[o]) continue;
      for (int j = r_.pre_begin[o]; j < r_.pre_begin[o + 1]; ++j) {
        int p = r_.pre[j];
        dependents_.push_back({o, first_dependent_[p]});
        first_dependent_[p] = static_cast<int>(dependents_.size()) - 1;
      }
    }
  }
}

void BlockedReach::unblock() {
  for (int f : lost_list_) lost_[f] = 0, first_waiter_[f] = -1;
  for (int o : touched_) mark_[o] = 0;
  waiters_.clear();
  lost_list_.clear();
  touched_.clear();
  blocked_ = -1;
  repaired_ = true;
}

void BlockedReach::block(int fact) {
  unblock();
  if (!reached_[fact]) return;  // none of its achievers fired: nothing changes
  blocked_ = fact;
  repaired_ = false;
  for (int a = r_.achievers_begin[fact]; a < r_.achievers_begin[fact + 1]; ++a) mark(r_.achievers[a], kBlocked);
  if (++stamp_ == 0) {  // the stamps wrapped around: forget them all
    std::fill(seen_.begin(), seen_.end(), 0);
    stamp_ = 1;
  }
}

bool BlockedReach::reached_without_repair(int f) {
  if (!depends(f)) return true;
  // Another operator that reaches it from facts that do not depend on the blocked ones.
  for (int a = r_.achievers_begin[f]; a < r_.achievers_begin[f + 1]; ++a) {
    int o = r_.achievers[a];
    if (!fired(o) || (mark_[o] & kBlocked)) continue;
    bool independent = true;
    for (int j = r_.pre_begin[o]; j < r_.pre_begin[o + 1] && independent; ++j) independent = !depends(r_.pre[j]);
    if (independent) return true;
  }
  repair();
  return !lost_[f];
}

// Whether f's support chain passes through a blocked operator (so it may be lost): depth first
// with a stack of its own, as chains can be long. Support chains are acyclic (an operator's
// preconditions were reached before what it first reached).
bool BlockedReach::depends(int f) {
  if (seen_[f] == stamp_) return depends_[f];
  frames_.assign(1, {f, -1});
  while (!frames_.empty()) {
    Frame& frame = frames_.back();
    const int o = support_[frame.fact];
    bool d = false, done = true;
    if (frame.next < 0) {
      if (o >= 0 && !(mark_[o] & kBlocked)) frame.next = r_.pre_begin[o];
      else d = o >= 0;  // in the state, or reached by a blocked operator
    }
    if (frame.next >= 0)
      for (; frame.next < r_.pre_begin[o + 1]; ++frame.next) {
        int p = r_.pre[frame.next];
        if (seen_[p] != stamp_) {
          done = false;
          break;
        }
        if (depends_[p]) {
          d = true;
          break;
        }
      }
    if (done) {
      seen_[frame.fact] = stamp_;
      depends_[frame.fact] = d;
      frames_.pop_back();
    } else {
      int p = r_.pre[frame.next];
      frames_.push_back({p, -1});
    }
  }
  return depends_[f];
}

void BlockedReach::repair() {
  repaired_ = true;
  const int fact = blocked_;
  // The facts `o` reached first may be lost with it.
  auto cut = [&](int o) {
    if (mark_[o] & kCut) return;
    mark(o, kCut);
    for (int k = support_begin_[o]; k < support_end_[o]; ++k) {
      int f = order_[k];
      if (!lost_[f]) lost_[f] = 1, lost_list_.push_back(f);
    }
  };
  // A fact true in the state stays reached; what its achievers first reached may not.
  if (support_[fact] >= 0) lost_[fact] = 1, lost_list_.push_back(fact);
  for (int a = r_.achievers_begin[fact]; a < r_.achievers_begin[fact + 1]; ++a) {
    int o = r_.achievers[a];
    if (fired(o)) cut(o);
  }
  // Everything whose support needs a lost fact, transitively.
  for (std::size_t i = 0; i < lost_list_.size(); ++i)
    for (int d = first_dependent_[lost_list_[i]]; d >= 0; d = dependents_[d].next) cut(dependents_[d].op);
  // Explore again from the rest. Only the operators that add a lost fact can change anything;
  // each waits on one lost precondition at a time (the ones before it are not lost, and a lost
  // fact only ever comes back), so its preconditions are read once in all.
  regained_.clear();
  auto fire = [&](int o) {
    for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) {
      int f = r_.eff[j];
      if (lost_[f] && f != fact) lost_[f] = 0, regained_.push_back(f);
    }
  };
  auto wait_or_fire = [&](int o, int j) {
    for (; j < r_.pre_begin[o + 1]; ++j) {
      int p = r_.pre[j];
      if (!lost_[p]) continue;
      waiting_at_[o] = j;
      waiters_.push_back({o, first_waiter_[p]});
      first_waiter_[p] = static_cast<int>(waiters_.size()) - 1;
      return;
    }
    fire(o);
  };
  for (int f : lost_list_) {
    if (!lost_[f]) continue;
    for (int a = r_.achievers_begin[f]; a < r_.achievers_begin[f + 1]; ++a) {
      int o = r_.achievers[a];
      if (!fired(o) || (mark_[o] & (kBlocked | kCandidate))) continue;
      mark(o, kCandidate);
      wait_or_fire(o, r_.pre_begin[o]);
    }
  }
  for (std::size_t i = 0; i < regained_.size(); ++i)
    for (int w = first_waiter_[regained_[i]]; w >= 0; w = waiters_[w].next) {
      int o = waiters_[w].op;
      wait_or_fire(o, waiting_at_[o] + 1);
    }
}

}  // namespace midas::planner
