#include "planner/route_bound.hpp"

#include <algorithm>

namespace midas::planner {
namespace {

// Back-chaining stops after this many landmarks per state: fewer landmarks give a smaller bound,
// never a wrong one.
constexpr std::size_t kMaxLandmarks = 64;
// Beyond this many places the tour is bounded by the farthest place alone (the exact shortest
// path through k places takes 2^k * k^2 steps).
constexpr std::size_t kMaxTourPlaces = 12;
// Arrivals are tried for at most this many enablers (2^n inner heuristics built on the initial state).
constexpr std::size_t kMaxArrivalChoices = 3;

bool contains(const std::vector<FactId>& v, FactId f) { return std::find(v.begin(), v.end(), f) != v.end(); }
void collapse_families(Task& t, const Navigation& navigation);

// Moves, the achievers of enablers (which add nothing else), and the deleters of the enablers
// whose arrivals are counted are the walk's to count.
Task without_travel_costs(const Task& task, const Navigation& navigation, const std::vector<FactId>& enablers,
                          const std::vector<FactId>& arrivals) {
  Task t = task;
  for (OperatorId o = 0; o < static_cast<OperatorId>(t.operators.size()); ++o) {
    Operator& op = t.operators[o];
    bool deletes = std::any_of(arrivals.begin(), arrivals.end(),
                               [&](FactId y) { return contains(op.del, y) && !contains(op.add, y); });
    if (navigation.is_move(o) || (op.add.size() == 1 && contains(enablers, op.add[0])) || deletes) op.cost = 0;
  }
  collapse_families(t, navigation);
  t.unit_cost = false;
  return t;
}

// A family of operators the same at every place but for the place (navigation.hpp) becomes one
// that needs no place: it does what each of them does, at their cost, with less, so the task stays
// a relaxation of the one before (and relaxed explorations see no difference, the place where the
// robot stands being reached at once), with far fewer operators to go through.
void collapse_families(Task& t, const Navigation& navigation) {
  std::vector<char> dropped(t.operators.size(), 0);
  for (int v = 0; v < navigation.variables(); ++v)
    for (const auto& family : navigation.families(v)) {
      if (std::any_of(family.begin(), family.end(), [&](OperatorId o) { return dropped[o] != 0; })) continue;
      Operator& kept = t.operators[family[0]];
      kept.pre.erase(std::remove_if(kept.pre.begin(), kept.pre.end(), [&](FactId f) { return navigation.variable_of(f) == v; }),
                     kept.pre.end());
      for (std::size_t i = 1; i < family.size(); ++i) dropped[family[i]] = 1;
    }
  std::size_t next = 0;
  for (std::size_t o = 0; o < t.operators.size(); ++o)
    if (!dropped[o]) {
      if (next != o) t.operators[next] = std::move(t.operators[o]);
      ++next;
    }
  t.operators.resize(next);
}

Task with_families_collapsed(const Task& task, const Navigation& navigation) {
  Task t = task;
  collapse_families(t, navigation);
  return t;
}

}  // namespace

std::vector<RouteBound::Enabler> RouteBound::find_enablers(const Task& task, const Navigation& navigation) {
  std::vector<Enabler> found;
  const auto ops = static_cast<OperatorId>(task.operators.size());
  for (int v = 0; v < navigation.variables(); ++v) {
    std::vector<FactId> common;
    bool first = true;
    for (OperatorId o = 0; o < ops; ++o) {
      if (navigation.move_variable(o) != v) continue;
      std::vector<FactId> pre;
      for (FactId f : task.operators[o].pre)
        if (navigation.variable_of(f) != v) pre.push_back(f);
      if (first) common = pre, first = false;
      else common.erase(std::remove_if(common.begin(), common.end(), [&](FactId f) { return !contains(pre, f); }),
                        common.end());
    }
    for (FactId y : common) {
      bool pure = true;
      Cost cheapest = kDeadEnd;
      for (OperatorId o = 0; o < ops && pure; ++o) {
        const Operator& op = task.operators[o];
        if (!contains(op.add, y)) continue;
        pure = op.add.size() == 1 && !navigation.is_move(o);
        cheapest = std::min(cheapest, op.cost);
      }
      bool known = std::any_of(found.begin(), found.end(), [&](const Enabler& e) { return e.fact == y; });
      if (pure && !known && cheapest != kDeadEnd && cheapest > 0 && found.size() < 64) found.push_back({y, v, cheapest});
    }
  }
  return found;
}

RouteBound::RouteBound(const Task& task, Navigation& navigation, const std::string& inner, const Mutexes* mutexes)
    : task_(task),
      navigation_(navigation),
      enablers_(find_enablers(task, navigation)),
      inner_name_(inner),
      landmark_task_(with_families_collapsed(task, navigation)),
      r_(landmark_task_),
      reach_(r_, task.num_facts()),
      index_(task.num_facts(), -1) {
  // What leaves an enabler false: deleting it without adding it, or needing it false, or needing a
  // fact that never holds with it.
  const auto& ops = landmark_task_.operators;
  undoes_.assign(ops.size(), 0);
  needs_false_.assign(ops.size(), 0);
  for (std::size_t o = 0; o < ops.size(); ++o) {
    const Operator& op = ops[o];
    for (std::size_t b = 0; b < enablers_.size(); ++b) {
      FactId y = enablers_[b].fact;
      if (contains(op.add, y)) continue;
      bool undone = contains(op.del, y) || contains(op.pre_neg, y) ||
                    (mutexes && std::any_of(op.pre.begin(), op.pre.end(), [&](FactId p) { return p != y && mutexes->mutex(p, y); }));
      if (undone) undoes_[o] |= std::uint64_t{1} << b;
      if (contains(op.pre_neg, y) ||
          (mutexes && std::any_of(op.pre.begin(), op.pre.end(), [&](FactId p) { return p != y && mutexes->mutex(p, y); })))
        needs_false_[o] |= std::uint64_t{1} << b;
      if (contains(op.del, y) && !contains(op.add, y)) {
        enablers_[b].deleters.push_back(static_cast<OperatorId>(o));
        enablers_[b].arrive_cost = std::min(enablers_[b].arrive_cost, op.cost);
      }
    }
  }
  configure(0);
}

void RouteBound::configure(std::uint64_t arrivals) {
  arrivals_ = arrivals;
  std::vector<FactId> enablers, counted;
  for (std::size_t b = 0; b < enablers_.size(); ++b) {
    enablers.push_back(enablers_[b].fact);
    if (arrivals >> b & 1) counted.push_back(enablers_[b].fact);
  }
  inner_.reset();
  free_moves_ = std::make_unique<Task>(without_travel_costs(task_, navigation_, enablers, counted));
  inner_ = make_heuristic(inner_name_, *free_moves_);
}

// Arrivals can be counted for enablers whose deleters are disjoint; which of them pays (the inner
// heuristic loses those deleters' costs) is decided by the estimate of the initial state.
void RouteBound::choose_arrivals(const Word* init) {
  std::vector<int> candidates;
  for (std::size_t b = 0; b < enablers_.size() && candidates.size() < kMaxArrivalChoices; ++b) {
    if (enablers_[b].deleters.empty() || enablers_[b].arrive_cost == kDeadEnd || enablers_[b].arrive_cost <= 0) continue;
    bool disjoint = std::all_of(candidates.begin(), candidates.end(), [&](int c) {
      for (OperatorId o : enablers_[b].deleters)
        if (contains(enablers_[c].deleters, o)) return false;
      return true;
    });
    if (disjoint) candidates.push_back(static_cast<int>(b));
  }
  std::uint64_t best = 0;
  configure(0);
  Cost best_h = evaluate(init);
  for (std::uint64_t subset = 1; subset < (std::uint64_t{1} << candidates.size()); ++subset) {
    std::uint64_t arrivals = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c)
      if (subset >> c & 1) arrivals |= std::uint64_t{1} << candidates[c];
    configure(arrivals);
    Cost h = evaluate(init);
    if (h != kDeadEnd && (best_h == kDeadEnd || h > best_h)) best_h = h, best = arrivals;
  }
  configure(best);
}

Cost RouteBound::enablers_false(int variable, const Word* state) const {
  Cost sum = 0;
  for (const Enabler& e : enablers_)
    if (e.variable == variable && !test(state, e.fact)) sum += e.cost;
  return sum;
}

// A fact not true now that every plan makes true: the goal's, and then the preconditions shared by
// every operator that could add a landmark first (its preconditions reachable without it). Such a
// precondition holds before the landmark is first achieved: an ordering, kept in before_.
bool RouteBound::find_landmarks(const Word* state) {
  // The search asks again for the state it expands, after evaluating it.
  const int words = (task_.num_facts() + 63) / 64;
  if (landmarks_known_ && std::equal(state, state + words, landmarks_state_.begin())) return landmarks_found_;
  landmarks_state_.assign(state, state + words);
  landmarks_known_ = true;
  landmarks_found_ = find_landmarks_anew(state);
  return landmarks_found_;
}

bool RouteBound::find_landmarks_anew(const Word* state) {
  for (FactId f : landmarks_) index_[f] = -1;
  landmarks_.clear();
  before_.clear();
  needs_place_.clear();
  left_false_.clear();
  arrive_false_.clear();
  auto add = [&](FactId f) {
    if (index_[f] >= 0) return index_[f];
    if (landmarks_.size() >= kMaxLandmarks) return -1;
    index_[f] = static_cast<int>(landmarks_.size());
    landmarks_.push_back(f);
    before_.push_back(0);
    needs_place_.push_back(-1);
    left_false_.push_back(0);
    arrive_false_.push_back(0);
    return index_[f];
  };
  for (FactId g : task_.goal)
    if (!test(state, g)) add(g);
  // One exploration of the state serves every landmark (blocked_reach.hpp).
  if (!landmarks_.empty()) reach_.explore(state);
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    const FactId fact = landmarks_[i];
    reach_.block(fact);
    int first_achievers = 0;
    std::uint64_t undone = ~std::uint64_t{0}, needs_false = ~std::uint64_t{0};
    shared_.clear();
    for (int a = r_.achievers_begin[fact]; a < r_.achievers_begin[fact + 1]; ++a) {
      int o = r_.achievers[a];
      bool possible = true;
      for (int j = r_.pre_begin[o]; j < r_.pre_begin[o + 1] && possible; ++j) possible = reach_.reached(r_.pre[j]);
      if (!possible) continue;
      undone &= o < static_cast<int>(undoes_.size()) ? undoes_[o] : 0;
      needs_false &= o < static_cast<int>(needs_false_.size()) ? needs_false_[o] : 0;
      const auto& pre = landmark_task_.operators[o].pre;
      if (first_achievers++ == 0) {
        shared_ = pre;
      } else {
        shared_.erase(std::remove_if(shared_.begin(), shared_.end(),
                                     [&](FactId f) { return std::find(pre.begin(), pre.end(), f) == pre.end(); }),
                      shared_.end());
      }
    }
    if (first_achievers == 0) return false;  // not even the relaxation reaches it
    left_false_[i] = undone;
    arrive_false_[i] = needs_false;
    for (FactId f : shared_) {
      // A place shared by every first achiever: the robot stands there when `fact` is first achieved.
      if (navigation_.variable_of(f) >= 0) needs_place_[i] = f;
      if (test(state, f)) continue;
      int j = add(f);
      if (j >= 0 && j < 64) before_[i] |= std::uint64_t{1} << j;
    }
  }
  // Close the orderings: what comes before what comes before.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < landmarks_.size() && i < 64; ++i) {
      std::uint64_t all = before_[i];
      for (std::size_t j = 0; j < landmarks_.size() && j < 64; ++j)
        if (before_[i] >> j & 1) all |= before_[j];
      if (all != before_[i]) before_[i] = all, changed = true;
    }
  }
  return true;
}

// The walk from place `from` to `to` where leaving `from` first costs `leave` (the enablers) and
// arriving costs `arrive` (the enablers undone again before the visit's landmark).
Cost RouteBound::step(int variable, int from, int to, Cost leave, Cost arrive) {
  if (from == to) return 0;
  Cost d = navigation_.static_distance(variable, from, to);
  return d == kDeadEnd ? kDeadEnd : d + leave + arrive;
}

// The cheapest walk from `here` (where driving off first costs `start`) through the visits, in an
// order that keeps every known ordering (a visit with `last` set ends the walk): a shortest
// Hamiltonian path by dynamic programming.
Cost RouteBound::shortest_tour(int variable, int here, Cost start, const std::vector<Visit>& visits) {
  const std::size_t k = visits.size();
  if (k == 0) return 0;
  if (k > kMaxTourPlaces) {
    Cost farthest = 0;
    for (const Visit& v : visits) farthest = std::max(farthest, navigation_.static_distance(variable, here, v.place));
    return farthest;
  }
  const std::size_t full = (std::size_t{1} << k) - 1;
  tour_.assign((full + 1) * k, kDeadEnd);
  for (std::size_t j = 0; j < k; ++j)
    if (visits[j].after == 0)
      tour_[(std::size_t{1} << j) * k + j] = step(variable, here, visits[j].place, start, visits[j].arrive);
  for (std::size_t mask = 1; mask <= full; ++mask)
    for (std::size_t j = 0; j < k; ++j) {
      Cost at = tour_[mask * k + j];
      if (at == kDeadEnd || !(mask >> j & 1)) continue;
      for (std::size_t n = 0; n < k; ++n) {
        if (mask >> n & 1 || (visits[n].after & ~mask) != 0) continue;
        Cost walk = step(variable, visits[j].place, visits[n].place, visits[j].leave, visits[n].arrive);
        if (walk == kDeadEnd) continue;
        Cost& next = tour_[(mask | std::size_t{1} << n) * k + n];
        next = std::min(next, at + walk);
      }
    }
  Cost best = kDeadEnd;
  for (std::size_t j = 0; j < k; ++j) best = std::min(best, tour_[full * k + j]);
  return best;
}

// The visits: where the robot stands when a landmark is first achieved, and a goal place last.
// False when the orderings contradict each other (the relaxation cannot see it; none are kept).
bool RouteBound::collect_visits(const Word* state, int v, bool after_move, std::vector<Visit>& visits) {
  visits.clear();
  of_landmark_.clear();
  for (std::size_t i = 0; i < landmarks_.size() && i < 64; ++i) {
    FactId f = landmarks_[i];
    bool place = navigation_.variable_of(f) == v;
    bool goal_place = place && std::find(task_.goal.begin(), task_.goal.end(), f) != task_.goal.end();
    if (goal_place) {
      visits.push_back({navigation_.place_of(f), 0, true});
    } else if (after_move && place) {
      continue;  // the route to the new place may have passed there
    } else if (needs_place_[i] >= 0 && navigation_.variable_of(needs_place_[i]) == v) {
      Cost leave = 0, arrive = 0;
      for (std::size_t b = 0; b < enablers_.size(); ++b) {
        if (enablers_[b].variable != v) continue;
        if (left_false_[i] >> b & 1) leave += enablers_[b].cost;
        if ((arrivals_ >> b & 1) && (arrive_false_[i] >> b & 1)) arrive += enablers_[b].arrive_cost;
      }
      visits.push_back({navigation_.place_of(needs_place_[i]), 0, false, leave, arrive});
    } else {
      continue;
    }
    of_landmark_.push_back(static_cast<int>(i));
  }
  if (after_move)
    for (FactId g : task_.goal)
      if (navigation_.variable_of(g) == v && test(state, g)) {
        visits.push_back({navigation_.place_of(g), 0, true});
        of_landmark_.push_back(-1);
      }
  if (visits.size() > 64) visits.resize(64);
  for (std::size_t a = 0; a < visits.size(); ++a)
    for (std::size_t b = 0; b < visits.size(); ++b) {
      if (a == b) continue;
      bool ordered = visits[a].last ? !visits[b].last
                                    : of_landmark_[b] >= 0 && (before_[of_landmark_[a]] >> of_landmark_[b] & 1) != 0;
      if (ordered) visits[a].after |= std::uint64_t{1} << b;
    }
  // An ordering both ways would be a contradiction the relaxation cannot see: keep none then.
  for (std::size_t a = 0; a < visits.size(); ++a)
    for (std::size_t b = 0; b < visits.size(); ++b)
      if ((visits[a].after >> b & 1) && (visits[b].after >> a & 1)) {
        for (Visit& x : visits) x.after = 0;
        return false;
      }
  return true;
}

// The walk of `variable` from where it stands in `state`, over the landmarks found for it; 0 where
// it stands nowhere.
Cost RouteBound::walk(const Word* state, int v) {
  int here = navigation_.current_place(v, state);
  if (here < 0) return 0;
  collect_visits(state, v, false, visits_);
  return shortest_tour(v, here, enablers_false(v, state), visits_);
}

Cost RouteBound::evaluate(const Word* state) {
  last_fixed_ = -1;
  if (!find_landmarks(state)) return kDeadEnd;
  Cost rest = inner_->evaluate(state);
  if (rest == kDeadEnd) return kDeadEnd;
  Cost travel = 0;
  for (int v = 0; v < navigation_.variables(); ++v) {
    Cost tour = walk(state, v);
    if (tour == kDeadEnd) return kDeadEnd;
    travel += tour;
  }
  last_fixed_ = rest;
  return rest + travel;
}

// The inner heuristic counts moves at no cost, so its estimate for the state a route left stays a
// bound here: every plan from here, after that route, is one from there at the same inner cost.
Cost RouteBound::evaluate_moved(const Word* state, Cost fixed) {
  last_fixed_ = -1;
  if (!find_landmarks(state)) return kDeadEnd;
  Cost travel = 0;
  for (int v = 0; v < navigation_.variables(); ++v) {
    Cost tour = walk(state, v);
    if (tour == kDeadEnd) return kDeadEnd;
    travel += tour;
  }
  last_fixed_ = fixed;
  return fixed + travel;
}

bool RouteBound::prepare_moved(const Word* state, Cost fixed) {
  if (fixed < 0 || !find_landmarks(state)) return false;
  moved_.resize(navigation_.variables());
  std::vector<Cost> walks(navigation_.variables());
  Cost travel = 0;
  for (int v = 0; v < navigation_.variables(); ++v) {
    walks[v] = walk(state, v);
    if (walks[v] == kDeadEnd) return false;
    travel += walks[v];
  }
  for (int v = 0; v < navigation_.variables(); ++v) {
    Tours& t = moved_[v];
    t.base = kDeadEnd;
    if (navigation_.current_place(v, state) < 0) continue;
    t.start = enablers_false(v, state);
    t.base = fixed + travel - walks[v];
    collect_visits(state, v, true, t.visits);
    prepare_tours(v, t);
  }
  return true;
}

// The shortest walks through the visits, backwards: rest[mask][j] is the cheapest way through the
// visits not in `mask`, in an order that keeps the orderings, from visit j (in `mask`).
void RouteBound::prepare_tours(int variable, Tours& t) {
  const std::size_t k = t.visits.size();
  t.rest.clear();
  if (k == 0 || k > kMaxTourPlaces) return;
  const std::size_t full = (std::size_t{1} << k) - 1;
  t.rest.assign((full + 1) * k, kDeadEnd);
  for (std::size_t j = 0; j < k; ++j) t.rest[full * k + j] = 0;
  for (std::size_t mask = full - 1; mask >= 1; --mask)
    for (std::size_t j = 0; j < k; ++j) {
      if (!(mask >> j & 1)) continue;
      Cost best = kDeadEnd;
      for (std::size_t n = 0; n < k; ++n) {
        if (mask >> n & 1 || (t.visits[n].after & ~mask) != 0) continue;
        Cost on = t.rest[(mask | std::size_t{1} << n) * k + n];
        if (on == kDeadEnd) continue;
        Cost walk = step(variable, t.visits[j].place, t.visits[n].place, t.visits[j].leave, t.visits[n].arrive);
        if (walk != kDeadEnd) best = std::min(best, walk + on);
      }
      t.rest[mask * k + j] = best;
    }
}

Cost RouteBound::moved(int variable, int place) {
  const Tours& t = moved_[variable];
  if (t.base == kDeadEnd) return 0;
  const std::size_t k = t.visits.size();
  Cost tour = k == 0 ? 0 : kDeadEnd;
  if (k > kMaxTourPlaces) {
    tour = 0;
    for (const Visit& v : t.visits) tour = std::max(tour, navigation_.static_distance(variable, place, v.place));
  } else {
    for (std::size_t j = 0; j < k; ++j) {
      if (t.visits[j].after != 0) continue;
      Cost first = step(variable, place, t.visits[j].place, t.start, t.visits[j].arrive);
      Cost on = t.rest[(std::size_t{1} << j) * k + j];
      if (first != kDeadEnd && on != kDeadEnd) tour = std::min(tour, first + on);
    }
  }
  return tour == kDeadEnd ? kDeadEnd : t.base + tour;
}

}  // namespace midas::planner
