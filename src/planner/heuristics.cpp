#include <algorithm>
#include <stdexcept>

#include "planner/heuristic.hpp"
#include "planner/relaxed.hpp"

namespace midas::planner {
namespace {

// The priority queue of Dijkstra over small integer costs: one bucket per cost, popped in order,
// each bucket last-in first-out. Costs beyond kMaxBucket go to a binary heap.
class BucketQueue {
 public:
  void clear() {
    for (std::size_t k = cursor_; k < buckets_.size(); ++k) buckets_[k].clear();
    cursor_ = 0;
    size_ = 0;
    overflow_.clear();
  }
  bool empty() const { return size_ == 0; }
  void push(Cost key, int value) {
    ++size_;
    if (key >= kMaxBucket) {
      overflow_.push_back({key, value});
      std::push_heap(overflow_.begin(), overflow_.end(), std::greater<>());
      return;
    }
    std::size_t k = static_cast<std::size_t>(key);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    if (k < cursor_) cursor_ = k;
    buckets_[k].push_back(value);
  }
  std::pair<Cost, int> pop() {
    --size_;
    while (cursor_ < buckets_.size() && buckets_[cursor_].empty()) ++cursor_;
    if (cursor_ < buckets_.size()) {
      int v = buckets_[cursor_].back();
      buckets_[cursor_].pop_back();
      return {static_cast<Cost>(cursor_), v};
    }
    std::pop_heap(overflow_.begin(), overflow_.end(), std::greater<>());
    auto top = overflow_.back();
    overflow_.pop_back();
    return top;
  }

 private:
  static constexpr Cost kMaxBucket = 1 << 16;
  std::vector<std::vector<int>> buckets_;
  std::size_t cursor_ = 0, size_ = 0;
  std::vector<std::pair<Cost, int>> overflow_;
};

// ------------------------------------------------------------------ blind

class Blind final : public Heuristic {
 public:
  explicit Blind(const Task& task) : task_(task) {
    min_cost_ = kDeadEnd;
    for (const auto& op : task.operators) min_cost_ = std::min(min_cost_, op.cost);
  }
  Cost evaluate(const Word* s) override {
    for (int f : task_.goal)
      if (!test(s, f)) return min_cost_ == kDeadEnd ? kDeadEnd : min_cost_;
    for (int f : task_.goal_neg)
      if (test(s, f)) return min_cost_ == kDeadEnd ? kDeadEnd : min_cost_;
    return 0;
  }

 private:
  const Task& task_;
  Cost min_cost_;
};

// ------------------------------------------------------------------ h^max

// Dijkstra over the relaxed task: the cost of a fact is the cheapest way to reach it where an
// operator's cost is its own plus the most expensive of its preconditions. Records for each
// operator its precondition choice (the precondition reached last, i.e. the costliest), which
// LM-cut needs.
class HmaxEngine {
 public:
  explicit HmaxEngine(const Task& task) : r_(task) {
    fact_cost_.resize(r_.num_facts);
    unsatisfied_.resize(r_.num_operators());
    choice_.resize(r_.num_operators());
    pre_cost_.resize(r_.num_operators());
    slot_.resize(r_.num_operators());
    supported_.resize(r_.num_facts);
    op_cost_ = r_.cost;
  }

  const RelaxedTask& relaxed() const { return r_; }
  std::vector<Cost>& op_cost() { return op_cost_; }
  Cost fact_cost(int f) const { return fact_cost_[f]; }
  bool reached(int op) const { return unsatisfied_[op] == 0; }
  int choice(int op) const { return choice_[op]; }
  // The reached operators whose chosen precondition is `f`: the justification graph's edges out of f.
  const std::vector<int>& supported_by(int f) const { return supported_[f]; }

  void run(const Word* state, int task_facts) {
    std::fill(fact_cost_.begin(), fact_cost_.end(), kDeadEnd);
    for (auto& list : supported_) list.clear();
    for (int o = 0; o < r_.num_operators(); ++o) unsatisfied_[o] = r_.pre_begin[o + 1] - r_.pre_begin[o];
    queue_.clear();
    auto reach = [&](int f, Cost c) {
      if (c < fact_cost_[f]) {
        fact_cost_[f] = c;
        queue_.push(c, f);
      }
    };
    reach(r_.truth, 0);
    for (int w = 0; w * 64 < task_facts; ++w) {
      Word bits = state[w];
      while (bits) {
        int f = w * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        reach(f, 0);
      }
    }
    while (!queue_.empty()) {
      auto [c, f] = queue_.pop();
      if (c > fact_cost_[f]) continue;
      for (int i = r_.pre_of_begin[f]; i < r_.pre_of_begin[f + 1]; ++i) {
        int o = r_.pre_of[i];
        if (--unsatisfied_[o] != 0) continue;
        choose(o, f);
        pre_cost_[o] = c;
        Cost next = c + op_cost_[o];
        for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j], next);
      }
    }
  }

  // After the costs of `lowered` operators went down: facts can only get cheaper, and only
  // through those operators or through operators whose chosen precondition got cheaper, so the
  // change is propagated from there instead of recomputing everything.
  void update(const std::vector<int>& lowered) {
    queue_.clear();
    auto reach = [&](int f, Cost c) {
      if (c < fact_cost_[f]) {
        fact_cost_[f] = c;
        queue_.push(c, f);
      }
    };
    for (int o : lowered) {
      if (unsatisfied_[o] != 0) continue;  // not reached (a conditional effect lowered with its operator)
      Cost next = pre_cost_[o] + op_cost_[o];
      for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j], next);
    }
    while (!queue_.empty()) {
      auto [c, f] = queue_.pop();
      if (c > fact_cost_[f]) continue;
      for (int i = r_.pre_of_begin[f]; i < r_.pre_of_begin[f + 1]; ++i) {
        int o = r_.pre_of[i];
        if (unsatisfied_[o] != 0 || choice_[o] != f) continue;
        // The chosen (costliest) precondition got cheaper: choose again.
        Cost most = -1;
        int chosen = f;
        for (int j = r_.pre_begin[o]; j < r_.pre_begin[o + 1]; ++j) {
          int p = r_.pre[j];
          if (fact_cost_[p] >= most) {  // ties: the later fact, as the first exploration does
            most = fact_cost_[p];
            chosen = p;
          }
        }
        if (chosen != f) {
          unchoose(o);
          choose(o, chosen);
        }
        if (most < pre_cost_[o]) {
          pre_cost_[o] = most;
          Cost next = most + op_cost_[o];
          for (int j = r_.eff_begin[o]; j < r_.eff_begin[o + 1]; ++j) reach(r_.eff[j], next);
        }
      }
    }
  }

 private:
  void choose(int o, int f) {
    choice_[o] = f;
    slot_[o] = static_cast<int>(supported_[f].size());
    supported_[f].push_back(o);
  }
  void unchoose(int o) {
    auto& list = supported_[choice_[o]];
    int moved = list.back();
    list[slot_[o]] = moved;
    slot_[moved] = slot_[o];
    list.pop_back();
  }

  RelaxedTask r_;
  std::vector<Cost> fact_cost_, op_cost_;
  std::vector<Cost> pre_cost_;  // per reached operator: the cost of its chosen precondition
  std::vector<int> unsatisfied_, choice_, slot_;
  std::vector<std::vector<int>> supported_;
  BucketQueue queue_;
};

class Hmax final : public Heuristic {
 public:
  explicit Hmax(const Task& task) : engine_(task), facts_(task.num_facts()) {}
  Cost evaluate(const Word* s) override {
    engine_.run(s, facts_);
    return engine_.fact_cost(engine_.relaxed().goal);
  }

 private:
  HmaxEngine engine_;
  int facts_;
};

// ------------------------------------------------------------------ LM-cut

// Helmert & Domshlak's landmark-cut heuristic: repeatedly compute h^max, find a cut of the
// justification graph between the state and the goal zone (facts from which the goal is reached
// by zero-cost operators), count the cheapest operator of the cut, and lower the cut's costs by
// that amount, until the goal costs nothing. The sum of the counted costs is admissible.
class LmCut final : public Heuristic {
 public:
  explicit LmCut(const Task& task) : engine_(task), facts_(task.num_facts()) {
    const RelaxedTask& r = engine_.relaxed();
    in_zone_.resize(r.num_facts);
    reached_.resize(r.num_facts);
    in_cut_.resize(r.num_operators());
    if (r.shared_costs) group_done_.assign(r.goal_operator, 0);
  }

  Cost evaluate(const Word* s) override {
    const RelaxedTask& r = engine_.relaxed();
    std::vector<Cost>& cost = engine_.op_cost();
    std::copy(r.cost.begin(), r.cost.end(), cost.begin());
    engine_.run(s, facts_);
    if (engine_.fact_cost(r.goal) == kDeadEnd) return kDeadEnd;
    Cost total = 0;
    while (engine_.fact_cost(r.goal) != 0) {
      mark_goal_zone();
      Cost cut_cost = find_cut(s);
      total += cut_cost;
      if (!r.shared_costs) {
        for (int o : cut_) cost[o] -= cut_cost;
        engine_.update(cut_);
        continue;
      }
      // The landmark is the set of task operators owning the cut's relaxed operators: each is
      // lowered once, with all its conditional effects (the plain LM-cut for conditional effects
      // that Röger, Pommerening and Helmert extend with context splitting, ECAI 2014).
      lowered_.clear();
      for (int o : cut_) {
        int g = r.owner[o];
        if (g < 0 || group_done_[g]) continue;
        group_done_[g] = 1;
        for (int i = r.units_begin[g]; i < r.units_begin[g + 1]; ++i) lowered_.push_back(r.units[i]);
      }
      for (int o : lowered_) {
        cost[o] -= cut_cost;
        if (o < static_cast<int>(group_done_.size())) group_done_[o] = 0;
      }
      engine_.update(lowered_);
    }
    return total;
  }

 private:
  void mark_goal_zone() {
    const RelaxedTask& r = engine_.relaxed();
    std::fill(in_zone_.begin(), in_zone_.end(), 0);
    stack_.clear();
    in_zone_[r.goal] = 1;
    stack_.push_back(r.goal);
    const auto& cost = engine_.op_cost();
    while (!stack_.empty()) {
      int f = stack_.back();
      stack_.pop_back();
      for (int i = r.achievers_begin[f]; i < r.achievers_begin[f + 1]; ++i) {
        int o = r.achievers[i];
        if (cost[o] != 0 || !engine_.reached(o)) continue;
        int p = engine_.choice(o);
        if (!in_zone_[p]) {
          in_zone_[p] = 1;
          stack_.push_back(p);
        }
      }
    }
  }

  // Facts reachable from the state without entering the goal zone; the operators that lead from
  // them into the zone form the cut. Returns the cut's cheapest cost.
  Cost find_cut(const Word* s) {
    const RelaxedTask& r = engine_.relaxed();
    std::fill(reached_.begin(), reached_.end(), 0);
    for (int o : cut_) in_cut_[o] = 0;
    cut_.clear();
    stack_.clear();
    auto visit = [&](int f) {
      if (!reached_[f] && !in_zone_[f]) {
        reached_[f] = 1;
        stack_.push_back(f);
      }
    };
    visit(r.truth);
    for (int w = 0; w * 64 < facts_; ++w) {
      Word bits = s[w];
      while (bits) {
        visit(w * 64 + __builtin_ctzll(bits));
        bits &= bits - 1;
      }
    }
    const auto& cost = engine_.op_cost();
    Cost cheapest = kDeadEnd;
    while (!stack_.empty()) {
      int f = stack_.back();
      stack_.pop_back();
      for (int o : engine_.supported_by(f)) {
        for (int j = r.eff_begin[o]; j < r.eff_begin[o + 1]; ++j) {
          int e = r.eff[j];
          if (in_zone_[e]) {
            if (!in_cut_[o]) {
              in_cut_[o] = 1;
              cut_.push_back(o);
              cheapest = std::min(cheapest, cost[o]);
            }
          } else {
            visit(e);
          }
        }
      }
    }
    return cheapest;
  }

  HmaxEngine engine_;
  int facts_;
  std::vector<char> in_zone_, reached_, in_cut_, group_done_;
  std::vector<int> stack_, cut_, lowered_;
};

}  // namespace

const NamedRegistry<HeuristicKind>& heuristics() {
  static const NamedRegistry<HeuristicKind> registry{
      "heuristic",
      {
          {"lmcut", "LM-cut, the landmark cuts of the relaxed task (admissible, the most informed)", true,
           [](const Task& t) -> std::unique_ptr<Heuristic> { return std::make_unique<LmCut>(t); }},
          {"hmax", "h^max, the costliest goal fact of the relaxed task (admissible)", true,
           [](const Task& t) -> std::unique_ptr<Heuristic> { return std::make_unique<Hmax>(t); }},
          {"blind", "the cheapest operator's cost outside the goal, 0 in it (uniform-cost search)", false,
           [](const Task& t) -> std::unique_ptr<Heuristic> { return std::make_unique<Blind>(t); }},
      }};
  return registry;
}

std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const Task& task) {
  return heuristics().at(name).make(task);
}

}  // namespace midas::planner
