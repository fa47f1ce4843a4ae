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

Task without_move_costs(const Task& task, const Navigation& navigation) {
  Task t = task;
  for (OperatorId o = 0; o < static_cast<OperatorId>(t.operators.size()); ++o)
    if (navigation.is_move(o)) t.operators[o].cost = 0;
  t.unit_cost = false;
  return t;
}

}  // namespace

RouteBound::RouteBound(const Task& task, Navigation& navigation, const std::string& inner)
    : task_(task),
      navigation_(navigation),
      free_moves_(without_move_costs(task, navigation)),
      inner_(make_heuristic(inner, free_moves_)),
      r_(task),
      reach_(r_, task.num_facts()),
      index_(task.num_facts(), -1) {}

// A fact not true now that every plan makes true: the goal's, and then the preconditions shared by
// every operator that could add a landmark first (its preconditions reachable without it). Such a
// precondition holds before the landmark is first achieved: an ordering, kept in before_.
bool RouteBound::find_landmarks(const Word* state) {
  for (FactId f : landmarks_) index_[f] = -1;
  landmarks_.clear();
  before_.clear();
  needs_place_.clear();
  auto add = [&](FactId f) {
    if (index_[f] >= 0) return index_[f];
    if (landmarks_.size() >= kMaxLandmarks) return -1;
    index_[f] = static_cast<int>(landmarks_.size());
    landmarks_.push_back(f);
    before_.push_back(0);
    needs_place_.push_back(-1);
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
    shared_.clear();
    for (int a = r_.achievers_begin[fact]; a < r_.achievers_begin[fact + 1]; ++a) {
      int o = r_.achievers[a];
      bool possible = true;
      for (int j = r_.pre_begin[o]; j < r_.pre_begin[o + 1] && possible; ++j) possible = reach_.reached(r_.pre[j]);
      if (!possible) continue;
      const auto& pre = task_.operators[o].pre;
      if (first_achievers++ == 0) {
        shared_ = pre;
      } else {
        shared_.erase(std::remove_if(shared_.begin(), shared_.end(),
                                     [&](FactId f) { return std::find(pre.begin(), pre.end(), f) == pre.end(); }),
                      shared_.end());
      }
    }
    if (first_achievers == 0) return false;  // not even the relaxation reaches it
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

// The cheapest walk from `here` through the visits, in an order that keeps every known ordering
// (a visit with `last` set ends the walk): a shortest Hamiltonian path by dynamic programming.
Cost RouteBound::shortest_tour(int variable, int here, const std::vector<Visit>& visits) {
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
    if (visits[j].after == 0) tour_[(std::size_t{1} << j) * k + j] = navigation_.static_distance(variable, here, visits[j].place);
  for (std::size_t mask = 1; mask <= full; ++mask)
    for (std::size_t j = 0; j < k; ++j) {
      Cost at = tour_[mask * k + j];
      if (at == kDeadEnd || !(mask >> j & 1)) continue;
      for (std::size_t n = 0; n < k; ++n) {
        if (mask >> n & 1 || (visits[n].after & ~mask) != 0) continue;
        Cost step = navigation_.static_distance(variable, visits[j].place, visits[n].place);
        if (step == kDeadEnd) continue;
        Cost& next = tour_[(mask | std::size_t{1} << n) * k + n];
        next = std::min(next, at + step);
      }
    }
  Cost best = kDeadEnd;
  for (std::size_t j = 0; j < k; ++j) best = std::min(best, tour_[full * k + j]);
  return best;
}

Cost RouteBound::evaluate(const Word* state) {
  if (!find_landmarks(state)) return kDeadEnd;
  Cost rest = inner_->evaluate(state);
  if (rest == kDeadEnd) return kDeadEnd;
  Cost travel = 0;
  for (int v = 0; v < navigation_.variables(); ++v) {
    int here = navigation_.current_place(v, state);
    if (here < 0) continue;
    // The visits: where the robot stands when a landmark is first achieved, and a goal place last.
    visits_.clear();
    std::vector<int> of_landmark;
    for (std::size_t i = 0; i < landmarks_.size() && i < 64; ++i) {
      FactId f = landmarks_[i];
      bool goal_place = navigation_.variable_of(f) == v && std::find(task_.goal.begin(), task_.goal.end(), f) != task_.goal.end();
      if (goal_place) {
        visits_.push_back({navigation_.place_of(f), 0, true});
      } else if (needs_place_[i] >= 0 && navigation_.variable_of(needs_place_[i]) == v) {
        visits_.push_back({navigation_.place_of(needs_place_[i]), 0, false});
      } else {
        continue;
      }
      of_landmark.push_back(static_cast<int>(i));
    }
    if (visits_.size() > 64) visits_.resize(64);
    for (std::size_t a = 0; a < visits_.size(); ++a)
      for (std::size_t b = 0; b < visits_.size(); ++b) {
        if (a == b) continue;
        bool ordered = visits_[a].last ? !visits_[b].last
                                       : (before_[of_landmark[a]] >> of_landmark[b] & 1) != 0;
        if (ordered) visits_[a].after |= std::uint64_t{1} << b;
      }
    // An ordering both ways would be a contradiction the relaxation cannot see: keep none then.
    for (std::size_t a = 0; a < visits_.size(); ++a)
      for (std::size_t b = 0; b < visits_.size(); ++b)
        if ((visits_[a].after >> b & 1) && (visits_[b].after >> a & 1)) {
          for (Visit& x : visits_) x.after = 0;
          a = b = visits_.size();
          break;
        }
    Cost tour = shortest_tour(v, here, visits_);
    if (tour == kDeadEnd) return kDeadEnd;
    travel += tour;
  }
  return rest + travel;
}

}  // namespace midas::planner
