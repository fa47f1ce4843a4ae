#include "planner/stubborn.hpp"

#include <algorithm>

namespace midas::planner {
namespace {

bool shares(const std::vector<FactId>& a, const std::vector<FactId>& b) {
  // Both sorted: the grounder sorts every fact list.
  auto i = a.begin(), j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i < *j) ++i;
    else if (*j < *i) ++j;
    else return true;
  }
  return false;
}

// o1 disables o2: applying o1 can make o2 inapplicable.
bool disables(const Operator& o1, const Operator& o2) {
  return shares(o1.del, o2.pre) || shares(o1.add, o2.pre_neg);
}

// The two orders of o1 and o2 can end in different states.
bool conflict(const Operator& o1, const Operator& o2) { return shares(o1.add, o2.del) || shares(o1.del, o2.add); }

constexpr std::size_t kTrialStates = 1000;
constexpr double kMinPruning = 0.2;  // keep pruning only if it removes at least this share

}  // namespace

StubbornSets::StubbornSets(const Task& task)
    : task_(task),
      achievers_(task.num_facts()),
      deleters_(task.num_facts()),
      needing_(task.num_facts()),
      needing_absent_(task.num_facts()),
      interference_(task.operators.size()),
      interference_known_(task.operators.size(), 0),
      in_set_(task.operators.size(), 0) {
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
    const Operator& op = task.operators[o];
    for (int f : op.add) achievers_[f].push_back(o);
    for (int f : op.del) deleters_[f].push_back(o);
    for (int f : op.pre) needing_[f].push_back(o);
    for (int f : op.pre_neg) needing_absent_[f].push_back(o);
  }
}

const std::vector<OperatorId>& StubbornSets::interfering(OperatorId o) {
  if (!interference_known_[o]) {
    // Only operators sharing a fact with o can interfere with it.
    const Operator& op = task_.operators[o];
    std::vector<OperatorId> candidates;
    auto collect = [&](const std::vector<FactId>& facts, const std::vector<std::vector<OperatorId>>& index) {
      for (int f : facts) candidates.insert(candidates.end(), index[f].begin(), index[f].end());
    };
    collect(op.pre, deleters_), collect(op.pre_neg, achievers_);
    collect(op.del, needing_), collect(op.add, needing_absent_);
    collect(op.add, deleters_), collect(op.del, achievers_);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    auto& out = interference_[o];
    for (OperatorId c : candidates) {
      if (c == o) continue;
      const Operator& other = task_.operators[c];
      if (disables(op, other) || disables(other, op) || conflict(op, other)) out.push_back(c);
    }
    interference_known_[o] = 1;
  }
  return interference_[o];
}

void StubbornSets::add(OperatorId o) {
  if (!in_set_[o]) {
    in_set_[o] = 1;
    set_.push_back(o);
    queue_.push_back(o);
  }
}

void StubbornSets::prune(const Word* s, std::vector<OperatorId>& applicable) {
  if (!active_ || applicable.empty()) return;
  // An unsatisfied goal; a goal state is left alone (it is never expanded anyway).
  int goal = -1;
  bool goal_absent = false;
  for (int f : task_.goal)
    if (!test(s, f) && (goal < 0 || achievers_[f].size() < achievers_[goal].size())) goal = f;
  if (goal < 0)
    for (int f : task_.goal_neg)
      if (test(s, f)) {
        goal = f;
        goal_absent = true;
        break;
      }
  if (goal < 0) return;

  for (OperatorId o : set_) in_set_[o] = 0;
  set_.clear();
  queue_.clear();
  for (OperatorId o : goal_absent ? deleters_[goal] : achievers_[goal]) add(o);
  while (!queue_.empty()) {
    OperatorId o = queue_.back();
    queue_.pop_back();
    const Operator& op = task_.operators[o];
    // A necessary enabling set: the achievers of one unsatisfied precondition (the one with fewest).
    const std::vector<OperatorId>* enabling = nullptr;
    for (int f : op.pre)
      if (!test(s, f) && (!enabling || achievers_[f].size() < enabling->size())) enabling = &achievers_[f];
    for (int f : op.pre_neg)
      if (test(s, f) && (!enabling || deleters_[f].size() < enabling->size())) enabling = &deleters_[f];
    if (enabling) {
      for (OperatorId e : *enabling) add(e);
    } else {
      for (OperatorId i : interfering(o)) add(i);
    }
  }
  std::size_t before = applicable.size();
  applicable.erase(std::remove_if(applicable.begin(), applicable.end(), [&](OperatorId o) { return !in_set_[o]; }),
                   applicable.end());
  ++calls_;
  before_ += before;
  after_ += applicable.size();
  pruned_ += before - applicable.size();
  if (calls_ == kTrialStates && static_cast<double>(after_) > (1.0 - kMinPruning) * static_cast<double>(before_))
    active_ = false;
}

}  // namespace midas::planner
