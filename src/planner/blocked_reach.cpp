#include "planner/blocked_reach.hpp"

#include <algorithm>
#include <bit>

namespace midas::planner {

BlockedReach::BlockedReach(const RelaxedTask& r, int task_facts)
    : r_(r),
      task_facts_(task_facts),
      pre_count_(r.num_operators()),
      reached_(r.num_facts, 0),
      unsatisfied_(r.num_operators(), 0),
      support_begin_(r.num_operators(), 0),
      support_end_(r.num_operators(), 0),
      lost_(r.num_facts, 0),
      mark_(r.num_operators(), 0),
      missing_(r.num_operators(), 0) {
  for (int o = 0; o < r.num_operators(); ++o) pre_count_[o] = r.pre_begin[o + 1] - r.pre_begin[o];
  order_.reserve(r.num_facts);
}

void BlockedReach::explore(const Word* state) {
  unblock();
  std::fill(reached_.begin(), reached_.end(), 0);
  std::copy(pre_count_.begin(), pre_count_.end(), unsatisfied_.begin());
  order_.clear();
  auto reach = [&](int f) {
    if (!reached_[f]) reached_[f] = 1, order_.push_back(f);
  };
  reach(r_.truth);
  // The state's true facts, word by word.
  const int words = (task_facts_ + 63) / 64;
  for (int w = 0; w < words; ++w)
    for (Word bits = state[w]; bits != 0; bits &= bits - 1) {
      int f = w * 64 + std::countr_zero(bits);
      if (f < task_facts_) reach(f);
    }
  for (std::size_t next = 0; next < order_.size(); ++next) {
    int f = order_[next];
    for (int i = r_.pre_of_begin[f]; i < r_.pre_of_begin[f + 1]; ++i) {
      int o = r_.pre_of[i];
      if (--unsatisfied_[o] != 0) continue;
      support_begin_[o] = static_cast<int>(order_.size());
      for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j]);
      support_end_[o] = static_cast<int>(order_.size());
    }
  }
}

void BlockedReach::unblock() {
  for (int f : lost_list_) lost_[f] = 0;
  for (int o : touched_) mark_[o] = 0, missing_[o] = 0;
  lost_list_.clear();
  touched_.clear();
}

// The facts `o` reached first may be lost with it.
void BlockedReach::lose_supported(int o) {
  if (mark_[o] & kCut) return;
  mark_[o] |= kCut;
  for (int k = support_begin_[o]; k < support_end_[o]; ++k) {
    int f = order_[k];
    if (!lost_[f]) lost_[f] = 1, lost_list_.push_back(f);
  }
}

void BlockedReach::block(int fact) {
  unblock();
  if (!reached_[fact]) return;  // none of its achievers fired: nothing changes
  auto touch = [&](int o) {
    if (!mark_[o]) touched_.push_back(o);
    mark_[o] |= kTouched;
  };
  lost_[fact] = 1;
  lost_list_.push_back(fact);
  for (int a = r_.achievers_begin[fact]; a < r_.achievers_begin[fact + 1]; ++a) {
    int o = r_.achievers[a];
    touch(o);
    mark_[o] |= kBlocked;
    if (fired(o)) lose_supported(o);
  }
  // Everything whose support needs a lost fact, transitively; missing_ counts the lost
  // preconditions of each operator that fired.
  for (std::size_t i = 0; i < lost_list_.size(); ++i) {
    int f = lost_list_[i];
    for (int p = r_.pre_of_begin[f]; p < r_.pre_of_begin[f + 1]; ++p) {
      int o = r_.pre_of[p];
      if (!fired(o)) continue;
      touch(o);
      ++missing_[o];
      lose_supported(o);
    }
  }
  // Explore again from the rest: first the lost facts an unblocked operator adds from the rest
  // alone, then what they enable.
  regained_.clear();
  auto regain = [&](int f) {
    if (lost_[f] && f != fact) lost_[f] = 0, regained_.push_back(f);
  };
  for (int f : lost_list_)
    for (int a = r_.achievers_begin[f]; a < r_.achievers_begin[f + 1] && lost_[f]; ++a) {
      int o = r_.achievers[a];
      if (fired(o) && !(mark_[o] & kBlocked) && missing_[o] == 0) regain(f);
    }
  for (std::size_t i = 0; i < regained_.size(); ++i) {
    int f = regained_[i];
    for (int p = r_.pre_of_begin[f]; p < r_.pre_of_begin[f + 1]; ++p) {
      int o = r_.pre_of[p];
      if (!fired(o) || --missing_[o] != 0 || (mark_[o] & kBlocked)) continue;
      for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) regain(r_.eff[j]);
    }
  }
}

}  // namespace midas::planner
