#include "planner/navigation.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>

namespace midas::planner {
namespace {

bool contains(const std::vector<FactId>& v, FactId f) { return std::find(v.begin(), v.end(), f) != v.end(); }

// One add replacing one needed fact: a move candidate, whatever its variable turns out to be.
bool replaces_one_fact(const Operator& op) {
  return op.add.size() == 1 && op.del.size() == 1 && op.add[0] != op.del[0] && contains(op.pre, op.del[0]) &&
         !contains(op.pre, op.add[0]);
}

int find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// A run of moves worth compressing is one that can take three or more moves.
constexpr int kMinimumRoute = 3;
// Each probe is a relaxed exploration of the whole task, and each trial of an operator's additions
// may explore most of it again (where items can be put down anywhere, every place passes); beyond
// this many explorations per state, or their work, places are kept as targets unprobed (more
// targets than needed cost time, never optimality).
constexpr int kProbesPerState = 8;

}  // namespace

Navigation::Navigation(const Task& task)
    : task_(task), move_of_(task.operators.size(), -1), place_of_(task.num_facts(), -1),
      variable_of_(task.num_facts(), -1), probe_(task) {
  const int facts = task.num_facts();
  const int ops = static_cast<int>(task.operators.size());
  std::vector<int> parent(facts);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> in_candidate(facts, 0);
  for (const auto& op : task.operators) {
    if (!replaces_one_fact(op)) continue;
    in_candidate[op.add[0]] = in_candidate[op.del[0]] = 1;
    parent[find(parent, op.add[0])] = find(parent, op.del[0]);
  }
  std::vector<std::vector<FactId>> groups;
  std::vector<int> group_index(facts, -1);
  for (FactId f = 0; f < facts; ++f) {
    if (!in_candidate[f]) continue;
    int root = find(parent, f);
    if (group_index[root] < 0) {
      group_index[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_index[root]].push_back(f);
  }

  std::vector<int> group_of(facts, -1);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (FactId f : groups[g]) group_of[f] = static_cast<int>(g);

  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& group = groups[g];
    if (group.size() < kMinimumRoute) continue;
    auto in_group = [&](FactId f) { return group_of[f] == static_cast<int>(g); };
    auto count_in = [&](const std::vector<FactId>& v) {
      return std::count_if(v.begin(), v.end(), in_group);
    };
    // Exactly one place holds at first, and only moves change the place.
    if (count_in(task.init) != 1 || count_in(task.goal) > 1 || count_in(task.goal_neg) > 0) continue;
    bool valid = true;
    std::vector<OperatorId> moves, place_free;
    for (OperatorId o = 0; o < ops && valid; ++o) {
      const Operator& op = task.operators[o];
      auto needs = count_in(op.pre);
      if (needs > 1 || count_in(op.pre_neg) > 0) valid = false;
      bool touches = count_in(op.add) > 0 || count_in(op.del) > 0;
      if (touches && !(replaces_one_fact(op) && in_group(op.add[0]) && in_group(op.del[0]))) valid = false;
      if (touches) moves.push_back(o);
      else if (needs == 0) place_free.push_back(o);
    }
    if (!valid || moves.empty()) continue;
    // Operators that need a place but are the same at every place (facing a scene that lies at
    // every waypoint): the same preconditions besides the place, the same effects and cost. They
    // count as place-free (the header): the copy at the run's start does what the one at its end
    // would.
    std::vector<int> place(facts, -1);
    for (std::size_t i = 0; i < group.size(); ++i) place[group[i]] = static_cast<int>(i);
    using Signature = std::tuple<std::vector<FactId>, std::vector<FactId>, std::vector<FactId>, std::vector<FactId>, Cost>;
    std::map<Signature, std::vector<OperatorId>> by_signature;
    for (OperatorId o = 0; o < ops; ++o) {
      const Operator& op = task.operators[o];
      if (count_in(op.pre) != 1 || count_in(op.add) > 0 || count_in(op.del) > 0) continue;
      Signature sig{{}, op.pre_neg, op.add, op.del, op.cost};
      for (FactId f : op.pre)
        if (!in_group(f)) std::get<0>(sig).push_back(f);
      std::sort(std::get<0>(sig).begin(), std::get<0>(sig).end());
      std::sort(std::get<1>(sig).begin(), std::get<1>(sig).end());
      std::sort(std::get<2>(sig).begin(), std::get<2>(sig).end());
      std::sort(std::get<3>(sig).begin(), std::get<3>(sig).end());
      by_signature[sig].push_back(o);
    }
    std::vector<std::vector<OperatorId>> everywhere;  // per family, its operator at each place
    std::vector<char> in_family(ops, 0);
    for (const auto& [sig, members] : by_signature) {
      std::vector<OperatorId> at(group.size(), -1);
      std::size_t covered = 0;
      for (OperatorId o : members) {
        for (FactId f : task.operators[o].pre)
          if (in_group(f) && at[place[f]] < 0) at[place[f]] = o, ++covered;
      }
      if (covered != group.size()) continue;
      for (OperatorId o : members) in_family[o] = 1;
      everywhere.push_back(std::move(at));
    }
    // Every move asks the same of the facts that place-free operators change (see the header).
    std::vector<char> changeable(facts, 0);
    auto changes = [&](OperatorId o) {
      for (FactId f : task.operators[o].add) changeable[f] = 1;
      for (FactId f : task.operators[o].del) changeable[f] = 1;
    };
    for (OperatorId o : place_free) changes(o);
    for (const auto& family : everywhere)
      for (OperatorId o : family) changes(o);
    auto asks = [&](const Operator& op) {
      std::vector<FactId> pos, neg;
      for (FactId f : op.pre)
        if (changeable[f] && !in_group(f)) pos.push_back(f);
      for (FactId f : op.pre_neg)
        if (changeable[f]) neg.push_back(f);
      std::sort(pos.begin(), pos.end());
      std::sort(neg.begin(), neg.end());
      return std::make_pair(pos, neg);
    };
    const auto first = asks(task.operators[moves[0]]);
    if (!std::all_of(moves.begin(), moves.end(), [&](OperatorId o) { return asks(task.operators[o]) == first; }))
      continue;

    Variable v;
    v.places = group;
    std::vector<std::vector<Edge>> out(group.size());
    for (OperatorId o : moves) out[place[task.operators[o].del[0]]].push_back({place[task.operators[o].add[0]], o});
    // Worth it only where some route from the start takes kMinimumRoute moves or more.
    int start = -1;
    for (FactId f : task.init)
      if (in_group(f)) start = place[f];
    std::vector<int> hops(group.size(), -1);
    std::vector<int> frontier{start};
    hops[start] = 0;
    int longest = 0;
    for (std::size_t i = 0; i < frontier.size(); ++i)
      for (const Edge& e : out[frontier[i]])
        if (hops[e.to] < 0) {
          hops[e.to] = hops[frontier[i]] + 1;
          longest = std::max(longest, hops[e.to]);
          frontier.push_back(e.to);
        }
    if (longest < kMinimumRoute) continue;

    v.edges_begin.push_back(0);
    for (auto& list : out) {
      v.edges.insert(v.edges.end(), list.begin(), list.end());
      v.edges_begin.push_back(static_cast<int>(v.edges.size()));
    }
    v.place_free = place_free;
    v.everywhere = std::move(everywhere);
    // What each place-needing operator, and the goal, needs besides the place.
    auto add_need = [&](int at, OperatorId o, const std::vector<FactId>& pre) {
      Need n{at, o, 0, static_cast<int>(v.need_facts.size()), 0, static_cast<int>(v.trial_facts.size()), 0};
      for (FactId f : pre)
        if (!in_group(f)) v.need_facts.push_back(f);
      n.facts_end = static_cast<int>(v.need_facts.size());
      if (o >= 0) {
        std::vector<FactId> removed = task.operators[o].del;
        std::sort(removed.begin(), removed.end());
        auto it = std::find(removed_sets_.begin(), removed_sets_.end(), removed);
        n.removed = static_cast<int>(it - removed_sets_.begin());
        if (it == removed_sets_.end()) removed_sets_.push_back(std::move(removed));
        v.trial_facts.insert(v.trial_facts.end(), task.operators[o].add.begin(), task.operators[o].add.end());
        v.trial_facts.push_back(group[at]);
      }
      n.trial_end = static_cast<int>(v.trial_facts.size());
      v.needs.push_back(n);
    };
    std::vector<char> is_move(ops, 0);
    for (OperatorId o : moves) is_move[o] = 1;
    for (OperatorId o = 0; o < ops; ++o) {
      const Operator& op = task.operators[o];
      if (is_move[o] || in_family[o]) continue;  // another variable's move that needs a place here is a need too
      for (FactId f : op.pre)
        if (in_group(f)) add_need(place[f], o, op.pre);
    }
    for (FactId f : task.goal)
      if (in_group(f)) add_need(place[f], -1, task.goal);
    // Deletions shared by many operators first (a drop at any place): one probe serves them all.
    std::vector<int> uses(removed_sets_.size(), 0);
    for (const Need& n : v.needs)
      if (n.op >= 0) ++uses[n.removed];
    std::stable_sort(v.needs.begin(), v.needs.end(), [&](const Need& a, const Need& b) {
      int ua = a.op >= 0 ? uses[a.removed] : 0, ub = b.op >= 0 ? uses[b.removed] : 0;
      return ua != ub ? ua > ub : a.removed < b.removed;
    });
    const int index = static_cast<int>(variables_.size());
    for (OperatorId o : moves) move_of_[o] = index;
    for (std::size_t i = 0; i < group.size(); ++i) place_of_[group[i]] = static_cast<int>(i), variable_of_[group[i]] = index;
    v.static_rows.resize(group.size());
    variables_.push_back(std::move(v));
  }

  reached_.assign(facts, 0);
  not_fired_.assign(ops, 0);
  std::size_t most = 0;
  for (const auto& v : variables_) most = std::max(most, v.places.size());
  distance_.assign(most, 0);
  via_.assign(most, -1);
  target_.assign(most, 0);
}

bool Navigation::enabled(const Word* state, const Operator& move, FactId from) const {
  for (FactId f : move.pre)
    if (f != from && !test(state, f)) return false;
  for (FactId f : move.pre_neg)
    if (test(state, f)) return false;
  return true;
}

// Marks in reached_ the facts that operators needing no place of `v` can make true from `state`,
// ignoring deletions and negative preconditions (so it never misses one).
void Navigation::reachable_without_moving(const Variable& v, const Word* state, int here) {
  const int facts = task_.num_facts();
  for (FactId f = 0; f < facts; ++f) reached_[f] = test(state, f) ? 1 : 0;
  // Few place-free operators in the domains that have navigation: a fixpoint over them is cheap.
  bool grew = true;
  free_here_ = v.place_free;
  for (const auto& family : v.everywhere) free_here_.push_back(family[here]);
  for (OperatorId o : free_here_) not_fired_[o] = 1;
  while (grew) {
    grew = false;
    for (OperatorId o : free_here_) {
      if (!not_fired_[o]) continue;
      const Operator& op = task_.operators[o];
      if (!std::all_of(op.pre.begin(), op.pre.end(), [&](FactId f) { return reached_[f]; })) continue;
      not_fired_[o] = 0;
      for (FactId f : op.add)
        if (!reached_[f]) reached_[f] = 1, grew = true;
    }
  }
}

// Cheapest routes from `source` over the edges `usable` accepts: distance[p] and the edge that
// reached p (via, when given).
template <typename Usable>
void Navigation::cheapest_routes(const Variable& v, int source, Usable usable, Cost* distance, int* via) const {
  const int n = static_cast<int>(v.places.size());
  std::fill(distance, distance + n, kDeadEnd);
  if (via) std::fill(via, via + n, -1);
  using Item = std::pair<Cost, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  distance[source] = 0;
  open.push({0, source});
  while (!open.empty()) {
    auto [d, p] = open.top();
    open.pop();
    if (d > distance[p]) continue;
    for (int e = v.edges_begin[p]; e < v.edges_begin[p + 1]; ++e) {
      const Edge& edge = v.edges[e];
      const Operator& op = task_.operators[edge.op];
      Cost next = d + op.cost;
      if (next >= distance[edge.to] || !usable(op, v.places[p])) continue;
      distance[edge.to] = next;
      if (via) via[edge.to] = e;
      open.push({next, edge.to});
    }
  }
}

void Navigation::dijkstra(const Variable& v, const Word* state, int source) {
  cheapest_routes(
      v, source, [&](const Operator& op, FactId from) { return enabled(state, op, from); }, distance_.data(),
      via_.data());
}

void Navigation::macros(const Word* state, std::vector<MacroMove>& out) {
  for (int index = 0; index < variables(); ++index) {
    const Variable& v = variables_[index];
    int here = current_place(index, state);
    if (here < 0) continue;
    reachable_without_moving(v, state, here);
    const int n = static_cast<int>(v.places.size());
    std::fill(target_.begin(), target_.begin() + n, 0);
    bool any = false;
    int probed = -1;  // the deletions the probe was last reset without
    int probes = 0;
    const std::size_t work_start = probe_.work(), budget = kProbesPerState * probe_.exploration_size();
    for (const Need& need : v.needs) {
      if (target_[need.place] || need.place == here) continue;
      bool ok = true;
      for (int i = need.facts_begin; i < need.facts_end && ok; ++i) ok = reached_[v.need_facts[i]];
      if (!ok) continue;
      // After the operator, from at most what the state and place-free operators give: is the
      // goal still reachable? If not, going there first is no start of a plan.
      if (need.op >= 0 && probe_.work() - work_start < budget && (probed == need.removed || probes < kProbesPerState)) {
        if (probed != need.removed) {
          probe_.reset(state, reached_, removed_sets_[need.removed]);
          probed = need.removed;
          ++probes;
        }
        trial_.assign(v.trial_facts.begin() + need.trial_begin, v.trial_facts.begin() + need.trial_end);
        if (!probe_.goal_reached_with(trial_, &removed_sets_[need.removed])) continue;
      }
      target_[need.place] = 1;
      any = true;
    }
    if (!any) continue;
    dijkstra(v, state, here);
    for (int p = 0; p < n; ++p)
      if (target_[p] && distance_[p] != kDeadEnd) out.push_back({index, v.places[here], v.places[p], distance_[p]});
  }
}

int Navigation::current_place(int v, const Word* state) const {
  const auto& places = variables_[v].places;
  for (std::size_t i = 0; i < places.size(); ++i)
    if (test(state, places[i])) return static_cast<int>(i);
  return -1;
}

Cost Navigation::static_distance(int variable, int from, int to) {
  Variable& v = variables_[variable];
  std::vector<Cost>& row = v.static_rows[from];
  if (row.empty()) {
    row.assign(v.places.size(), kDeadEnd);
    cheapest_routes(v, from, [](const Operator&, FactId) { return true; }, row.data(), nullptr);
  }
  return row[to];
}

std::vector<OperatorId> Navigation::route(const Word* state, const MacroMove& macro) {
  const Variable& v = variables_[macro.variable];
  std::vector<OperatorId> moves;
  dijkstra(v, state, place_of_[macro.from]);
  int p = place_of_[macro.to];
  if (distance_[p] == kDeadEnd) return moves;
  while (via_[p] >= 0) {
    const Edge& e = v.edges[via_[p]];
    moves.push_back(e.op);
    p = place_of_[task_.operators[e.op].del[0]];
  }
  std::reverse(moves.begin(), moves.end());
  return moves;
}

}  // namespace midas::planner
