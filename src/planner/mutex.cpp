#include "planner/mutex.hpp"

#include <algorithm>
#include <map>

namespace midas::planner {
namespace {

using Bits = std::uint64_t;

bool bit(const Bits* row, FactId f) { return (row[f >> 6] >> (f & 63)) & 1u; }
void put(Bits* row, FactId f) { row[f >> 6] |= Bits{1} << (f & 63); }

}  // namespace

std::optional<Mutexes> Mutexes::compute(const Task& task, int max_facts, std::uint64_t max_steps) {
  const int n = task.num_facts();
  if (n > max_facts) return std::nullopt;
  Mutexes m;
  const std::size_t W = m.words_ = static_cast<std::size_t>((n + 63) / 64);
  m.rows_.assign(static_cast<std::size_t>(n) * W, 0);
  // When each fact's row last changed, and when each operator was last looked at: an operator
  // can give new pairs only after a row of one of its preconditions grew.
  std::uint64_t tick = 1;
  std::vector<std::uint64_t> row_tick(static_cast<std::size_t>(n), 0);
  std::uint64_t reached_tick = 1;
  std::vector<Bits> reached(W, 0);
  for (FactId p : task.init) {
    put(reached.data(), p);
    row_tick[p] = tick;
    for (FactId q : task.init) put(m.rows_.data() + m.row(p), q);
  }
  const auto& ops = task.operators;
  std::vector<std::uint64_t> op_tick(ops.size(), 0);
  std::vector<Bits> premask(W), candidates(W);
  auto add_pair = [&](FactId a, FactId b) {
    Bits* ra = m.rows_.data() + m.row(a);
    if (bit(ra, b)) return false;
    put(ra, b);
    put(m.rows_.data() + m.row(b), a);
    row_tick[a] = row_tick[b] = ++tick;
    return true;
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t o = 0; o < ops.size(); ++o) {
      const Operator& op = ops[o];
      std::uint64_t latest = reached_tick;
      for (FactId p : op.pre) latest = std::max(latest, row_tick[p]);
      if (latest <= op_tick[o]) continue;
      op_tick[o] = tick;
      m.steps_ += (op.pre.size() + op.add.size() + 2) * W;
      if (m.steps_ > max_steps) return std::nullopt;
      // Applicable in the h^2 sense: every precondition pair may hold together.
      std::fill(premask.begin(), premask.end(), 0);
      for (FactId p : op.pre) put(premask.data(), p);
      bool applicable = true;
      for (FactId p : op.pre) {
        const Bits* rp = m.rows_.data() + m.row(p);
        for (std::size_t w = 0; w < W && applicable; ++w) applicable = (rp[w] & premask[w]) == premask[w];
        if (!applicable) break;
      }
      if (!applicable) continue;
      // The facts that may hold with all of the preconditions and that the operator leaves alone:
      // each may hold with each of its additions afterwards.
      candidates = reached;
      for (FactId p : op.pre) {
        const Bits* rp = m.rows_.data() + m.row(p);
        for (std::size_t w = 0; w < W; ++w) candidates[w] &= rp[w];
      }
      for (FactId d : op.del) candidates[d >> 6] &= ~(Bits{1} << (d & 63));
      for (FactId a : op.add) {
        if (!bit(reached.data(), a)) {
          put(reached.data(), a);
          reached_tick = ++tick;
          changed = true;
        }
        for (FactId b : op.add) changed |= add_pair(a, b);
      }
      for (FactId a : op.add) {
        const Bits* ra = m.rows_.data() + m.row(a);
        for (std::size_t w = 0; w < W; ++w) {
          Bits fresh = candidates[w] & ~ra[w];
          while (fresh) {
            FactId q = static_cast<FactId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh)));
            fresh &= fresh - 1;
            add_pair(a, q);
            changed = true;
          }
        }
      }
    }
  }
  std::size_t possible = 0;
  for (Bits w : m.rows_) possible += static_cast<std::size_t>(__builtin_popcountll(w));
  m.mutex_pairs_ = (static_cast<std::size_t>(n) * static_cast<std::size_t>(n) - possible) / 2;
  return m;
}

std::vector<OperatorId> Mutexes::never_applicable(const Task& task) const {
  std::vector<OperatorId> out;
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
    const auto& pre = task.operators[o].pre;
    bool never = false;
    for (std::size_t i = 0; i < pre.size() && !never; ++i)
      for (std::size_t j = i; j < pre.size() && !never; ++j) never = mutex(pre[i], pre[j]);
    if (never) out.push_back(o);
  }
  return out;
}

std::optional<std::pair<FactId, FactId>> Mutexes::goal_mutex(const Task& task) const {
  for (std::size_t i = 0; i < task.goal.size(); ++i)
    for (std::size_t j = i; j < task.goal.size(); ++j)
      if (mutex(task.goal[i], task.goal[j])) return std::make_pair(task.goal[i], task.goal[j]);
  return std::nullopt;
}

std::string Mutexes::explain(const Task& task, FactId a, FactId b) const {
  const std::string& an = task.facts[a];
  const std::string& bn = task.facts[b];
  if (a == b) return an + " can never become true";
  // For each way of making one true, what rules the other out, once per action schema.
  auto ways = [&](FactId made, FactId other) {
    std::map<std::string, std::string> by_action;
    std::vector<std::string> order;
    for (const Operator& op : task.operators) {
      if (!std::binary_search(op.add.begin(), op.add.end(), made) || by_action.count(op.action)) continue;
      std::string why;
      if (std::binary_search(op.del.begin(), op.del.end(), other)) {
        why = "ends " + task.facts[other];
      } else {
        for (FactId p : op.pre)
          if (mutex(p, other)) {
            why = "needs " + task.facts[p] + ", which never holds with " + task.facts[other];
            break;
          }
      }
      if (why.empty()) continue;  // its own preconditions never hold together
      by_action[op.action] = why;
      order.push_back(op.action);
    }
    std::string out;
    for (std::size_t i = 0; i < order.size() && i < 3; ++i)
      out += (i ? "; " : "") + order[i] + " " + by_action[order[i]];
    if (order.size() > 3) out += "; and " + std::to_string(order.size() - 3) + " more action(s)";
    if (order.empty()) out = "no action that can apply makes " + task.facts[made] + " true";
    return out;
  };
  return an + " and " + bn + " can never hold together: they do not both hold at the start, and every action that " +
         "makes one of them true rules the other out (" + ways(a, b) + "; " + ways(b, a) + ")";
}

}  // namespace midas::planner
