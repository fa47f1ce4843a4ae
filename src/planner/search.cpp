#include "planner/search.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <unordered_map>

#include "planner/apply.hpp"
#include "planner/navigation.hpp"
#include "planner/state.hpp"
#include "planner/stubborn.hpp"
#include "planner/symmetry.hpp"

namespace midas::planner {
namespace {

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// Finds the applicable operators of a state quickly: each operator is filed under one of its
// preconditions (the one with fewest operators filed so far), so only operators whose filed
// fact is true are checked in full.
class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const Task& task) : task_(task), by_fact_(task.num_facts()) {
    std::vector<std::size_t> load(task.num_facts(), 0);
    for (const auto& op : task.operators)
      for (int f : op.pre) ++load[f];
    for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) {
      const auto& op = task.operators[o];
      if (op.pre.empty()) {
        always_.push_back(o);
        continue;
      }
      int best = *std::min_element(op.pre.begin(), op.pre.end(), [&](int a, int b) { return load[a] < load[b]; });
      by_fact_[best].push_back(o);
    }
  }

  template <typename Visit>
  void for_each_applicable(const Word* s, Visit visit) const {
    for (OperatorId o : always_)
      if (applicable(s, task_.operators[o])) visit(o);
    int words = (task_.num_facts() + 63) / 64;
    for (int w = 0; w < words; ++w) {
      Word bits = s[w];
      while (bits) {
        int f = w * 64 + __builtin_ctzll(bits);
        bits &= bits - 1;
        for (OperatorId o : by_fact_[f])
          if (applicable(s, task_.operators[o])) visit(o);
      }
    }
  }

 private:
  static bool applicable(const Word* s, const Operator& op) {
    for (int f : op.pre)
      if (!test(s, f)) return false;
    for (int f : op.pre_neg)
      if (test(s, f)) return false;
    return true;
  }

  const Task& task_;
  std::vector<std::vector<OperatorId>> by_fact_;
  std::vector<OperatorId> always_;
};

bool is_goal(const Task& task, const Word* s) {
  for (int f : task.goal)
    if (!test(s, f)) return false;
  for (int f : task.goal_neg)
    if (test(s, f)) return false;
  return true;
}

struct OpenEntry {
  Cost f, h;
  StateId id;
  // std::push_heap builds a max-heap: "less" means "expanded later". Lower f first, then lower
  // h (deeper), then the newer state.
  bool operator<(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return id < o.id;
  }
};

struct Node {
  Cost g = kDeadEnd;
  Cost h = 0;
  StateId parent = -1;
  OperatorId op = -1;  // the operator that led here, or macro_step(i) for the i-th macro move generated
  bool closed = false;
  // A macro move's successor is first queued with the bound h(parent) - cost, which is admissible
  // (h(parent) <= h*(parent) <= cost + h*(child)), or the heuristic's bound for it when it has one
  // (Heuristic::moved); most are never evaluated, as their f is too high.
  bool evaluated = true;
  Cost fixed = -1;  // the part of its estimate that moves leave admissible (Heuristic::fixed_part), or -1
};

constexpr OperatorId macro_step(std::size_t i) { return -2 - static_cast<OperatorId>(i); }
constexpr std::size_t macro_index(OperatorId op) { return static_cast<std::size_t>(-2 - op); }

}  // namespace

// Turns a path through canonical states back into operators on the real objects: the real state
// is kept with the permutation that maps it onto the canonical one, and each canonical operator
// is mapped back through that permutation's inverse.
std::vector<OperatorId> unfold_symmetric_path(const Task& task, ObjectSymmetry& symmetry, const std::vector<Word>& init,
                                              const std::vector<std::vector<Word>>& states,
                                              const std::vector<OperatorId>& ops) {
  // ADL compiles a disjunctive precondition into copies of one name: the image is the copy that
  // applies in the real state.
  std::unordered_map<std::string, std::vector<OperatorId>> by_name;
  for (OperatorId o = 0; o < static_cast<OperatorId>(task.operators.size()); ++o) by_name[task.operators[o].name()].push_back(o);
  Successor successor(task);
  const int words = static_cast<int>(init.size());
  std::vector<Word> real = init, canonical(words), child(words), next(words);
  std::vector<int> sigma, tau, inverse;
  symmetry.canonicalize(real.data(), canonical.data(), sigma);
  std::vector<OperatorId> plan;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Operator& op = task.operators[ops[i]];
    inverse.assign(sigma.size(), 0);
    for (std::size_t x = 0; x < sigma.size(); ++x) inverse[sigma[x]] = static_cast<int>(x);
    std::string name = op.action;
    for (int o : op.objects) name += " " + task.objects[inverse[o]];
    auto it = by_name.find(name);
    if (it == by_name.end()) throw std::logic_error("symmetric image of an operator is missing: " + name);
    OperatorId image = -1;
    for (OperatorId candidate : it->second) {
      const Operator& c = task.operators[candidate];
      bool applies = true;
      for (int f : c.pre) applies = applies && test(real.data(), f);
      for (int f : c.pre_neg) applies = applies && !test(real.data(), f);
      if (applies) {
        image = candidate;
        break;
      }
    }
    if (image < 0) throw std::logic_error("symmetric image of an operator is not applicable: " + name);
    successor.apply(real.data(), task.operators[image], next.data());
    real.swap(next);
    plan.push_back(image);
    // The canonical child as the search made it, and the permutation that led there.
    successor.apply(states[i].data(), op, child.data());
    symmetry.canonicalize(child.data(), canonical.data(), tau);
    for (auto& x : sigma) x = tau[x];
  }
  return plan;
}

namespace {

// The operators from the initial state to `goal`: each macro move unrolled into its route, and
// with symmetry, mapped back from canonical states onto the real objects.
std::vector<OperatorId> extract_plan(const Task& task, const StateRegistry& registry, const std::vector<Node>& nodes,
                                     StateId goal, const std::vector<MacroMove>& macros, Navigation* navigation,
                                     ObjectSymmetry* symmetry, const std::vector<Word>& init) {
  std::vector<StateId> path;
  for (StateId s = goal; nodes[s].parent >= 0; s = nodes[s].parent) path.push_back(s);
  std::reverse(path.begin(), path.end());
  std::vector<OperatorId> plan;
  std::vector<std::vector<Word>> parents;  // the (canonical) state each operator applies to
  Successor successor(task);
  std::vector<Word> next(registry.words());
  for (StateId s : path) {
    const Word* from = registry.get(nodes[s].parent);
    std::vector<Word> state(from, from + registry.words());
    OperatorId step = nodes[s].op;
    std::vector<OperatorId> ops{step};
    if (step <= macro_step(0)) ops = navigation->route(state.data(), macros[macro_index(step)]);
    if (ops.empty()) throw std::logic_error("a macro move's route is gone when the plan is read back");
    for (OperatorId o : ops) {
      parents.push_back(state);
      plan.push_back(o);
      successor.apply(state.data(), task.operators[o], next.data());
      state.swap(next);
    }
  }
  if (symmetry) plan = unfold_symmetric_path(task, *symmetry, init, parents, plan);
  return plan;
}

}  // namespace

SearchResult astar(const Task& task, Heuristic& heuristic, const SearchLimits& limits, const SearchOptions& options,
                   ObjectSymmetry* symmetry, Navigation* navigation) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SearchResult result;
  SearchStats& stats = result.stats;
  auto finish = [&](SearchOutcome outcome) {
    result.outcome = outcome;
    stats.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };
  if (task.trivially_unsolvable) return finish(SearchOutcome::Unsolvable);

  try {
    SuccessorGenerator successors(task);
    Successor successor(task);
    const bool adl = task.is_adl();
    if (navigation) stats.navigation_variables = navigation->variables();
    std::unique_ptr<StubbornSets> stubborn;
    if (options.stubborn_sets) stubborn = std::make_unique<StubbornSets>(task);
    std::vector<MacroMove> macros, generated_macros;
    std::vector<OperatorId> all_applicable;
    auto out_of_time = [&] {
      if (limits.cancel && limits.cancel->load(std::memory_order_relaxed)) return true;
      return limits.time_seconds > 0 && std::chrono::duration<double>(Clock::now() - start).count() > limits.time_seconds;
    };
    bool timed_out = false;
    std::vector<OperatorId> applicable;
    StateRegistry registry(task.num_facts());
    std::vector<Node> nodes;
    std::vector<OpenEntry> open;
    std::vector<Word> buffer(registry.words(), 0), parent(registry.words(), 0), canonical(registry.words(), 0);
    std::vector<int> permutation;
    // The state to store for `state`: itself, or its orbit's canonical state.
    auto representative = [&](const std::vector<Word>& state) -> const Word* {
      if (!symmetry) return state.data();
      symmetry->canonicalize(state.data(), canonical.data(), permutation);
      return canonical.data();
    };

    for (int f : task.init) set(buffer.data(), f);
    const std::vector<Word> init_state = buffer;
    bool fresh = false;
    StateId init = registry.insert(representative(buffer), fresh);
    Cost h0 = heuristic.evaluate(registry.get(init));
    ++stats.evaluated;
    stats.initial_h = h0 == kDeadEnd ? -1 : h0;
    if (h0 == kDeadEnd) return finish(SearchOutcome::Unsolvable);
    nodes.push_back(Node{0, h0, -1, -1, false, true, heuristic.fixed_part()});
    open.push_back({h0, h0, init});

    while (!open.empty()) {
      std::pop_heap(open.begin(), open.end());
      OpenEntry top = open.back();
      open.pop_back();
      Node& node = nodes[top.id];
      if (node.closed || top.f != node.g + node.h) continue;  // a stale entry
      const Word* state = registry.get(top.id);
      if (!node.evaluated) {
        node.evaluated = true;
        // A macro move's successor keeps the fixed part of the state it left: only its walk is new.
        Cost h;
        if (node.fixed >= 0) {
          h = heuristic.evaluate_moved(state, node.fixed);
          ++stats.walks_only;
        } else {
          h = heuristic.evaluate(state);
          node.fixed = heuristic.fixed_part();
        }
        ++stats.evaluated;
        if (out_of_time()) return finish(SearchOutcome::TimeLimit);
        if (h == kDeadEnd) {
          ++stats.dead_ends;
          node.h = kDeadEnd;
          node.closed = true;
          continue;
        }
        if (h > node.h) {
          node.h = h;
          open.push_back({node.g + h, h, top.id});
          std::push_heap(open.begin(), open.end());
          continue;
        }
      }
      node.closed = true;
      if (is_goal(task, state)) {
        result.cost = node.g;
        result.plan = extract_plan(task, registry, nodes, top.id, generated_macros, navigation, symmetry,
                                   init_state);
        return finish(SearchOutcome::PlanFound);
      }
      ++stats.expanded;
      // The clock at every expansion and evaluation (one may take milliseconds on a large task;
      // reading the clock costs nanoseconds), the resident size, read from /proc, seldom.
      if (out_of_time()) return finish(SearchOutcome::TimeLimit);
      if ((stats.expanded & 1023) == 0 && limits.memory_bytes > 0 && resident_bytes() > limits.memory_bytes)
        return finish(SearchOutcome::MemoryLimit);
      const Cost g = node.g;
      const Cost fixed = node.fixed;
      // Copy the parent: inserting successors may move the registry's pool.
      std::copy(state, state + registry.words(), parent.begin());
      applicable.clear();
      successors.for_each_applicable(parent.data(), [&](OperatorId o) { applicable.push_back(o); });
      bool with_macros = navigation != nullptr;
      if (stubborn) {
        if (navigation) all_applicable = applicable;
        stubborn->prune(parent.data(), applicable);
        // Some optimal plan starts with an operator of the stubborn set. If none of them is a move,
        // that operator is expanded and no macro is needed; if one is, a compressed plan need not
        // start with it (navigation.hpp moves place-free operators before runs of moves), so the
        // state is expanded in full.
        if (navigation) {
          if (std::any_of(applicable.begin(), applicable.end(), [&](OperatorId o) { return navigation->is_move(o); }))
            applicable = all_applicable;
          else
            with_macros = false;
        }
      }
      if (navigation)
        applicable.erase(std::remove_if(applicable.begin(), applicable.end(),
                                        [&](OperatorId o) { return navigation->is_move(o); }),
                         applicable.end());
      const Cost parent_h = node.h;
      // A successor reached at new_g through `step`; `lazy_h` >= 0 queues it unevaluated (a macro).
      // A macro's successor also inherits the parent's fixed part (`fixed`).
      auto reach = [&](OperatorId step, Cost new_g, Cost lazy_h) {
        ++stats.generated;
        bool is_new = false;
        StateId id = registry.insert(representative(buffer), is_new);
        if (is_new) {
          // The fixed part holds for the state the macro reached; under symmetry the state stored
          // may be its image, for which a cost partitioning that symmetry does not preserve could
          // say more: then it is evaluated anew.
          bool permuted = symmetry && !std::equal(buffer.begin(), buffer.end(), canonical.begin());
          Cost h = lazy_h, child_fixed = permuted ? -1 : fixed;
          if (lazy_h < 0) {
            h = heuristic.evaluate(registry.get(id));
            child_fixed = heuristic.fixed_part();
            ++stats.evaluated;
            timed_out = out_of_time();
          }
          nodes.push_back(Node{new_g, h, top.id, step, false, lazy_h < 0, child_fixed});
          if (h == kDeadEnd) {
            ++stats.dead_ends;
            nodes.back().closed = true;
            return;
          }
          open.push_back({new_g + h, h, id});
          std::push_heap(open.begin(), open.end());
          return;
        }
        Node& known = nodes[id];
        if (known.h == kDeadEnd || new_g >= known.g) return;
        if (known.closed) {
          known.closed = false;
          ++stats.reopened;
        }
        known.g = new_g;
        known.parent = top.id;
        known.op = step;
        open.push_back({new_g + known.h, known.h, id});
        std::push_heap(open.begin(), open.end());
      };
      // The macro moves and their bounds first, while the heuristic still knows this state.
      bool bounded = false;
      if (with_macros) {
        macros.clear();
        navigation->macros(parent.data(), macros);
        bounded = !macros.empty() && fixed >= 0 && heuristic.prepare_moved(parent.data(), fixed);
      }
      for (OperatorId o : applicable) {
        const Operator& op = task.operators[o];
        if (adl) {
          successor.apply(parent.data(), op, buffer.data());
        } else {
          std::copy(parent.begin(), parent.end(), buffer.begin());
          for (int f : op.del) clear(buffer.data(), f);
          for (int f : op.add) set(buffer.data(), f);
        }
        reach(o, g + op.cost, -1);
        if (timed_out) return finish(SearchOutcome::TimeLimit);
      }
      if (with_macros) {
        for (const MacroMove& m : macros) {
          std::copy(parent.begin(), parent.end(), buffer.begin());
          clear(buffer.data(), m.from);
          set(buffer.data(), m.to);
          ++stats.macro_moves;
          generated_macros.push_back(m);
          Cost bound = std::max<Cost>(0, parent_h - m.cost);
          if (bounded) {
            Cost moved = heuristic.moved(m.variable, navigation->place_of(m.to));
            bound = moved == kDeadEnd ? kDeadEnd : std::max(bound, moved);
          }
          reach(macro_step(generated_macros.size() - 1), g + m.cost, bound);
        }
      }
      if (stubborn) stats.pruned = stubborn->pruned();
    }
    return finish(SearchOutcome::Unsolvable);
  } catch (const std::bad_alloc&) {
    return finish(SearchOutcome::MemoryLimit);
  }
}

}  // namespace midas::planner
