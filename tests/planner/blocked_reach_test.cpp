#include <gtest/gtest.h>

#include <random>

#include "planner/blocked_reach.hpp"
#include "planner/ground.hpp"
#include "tasks.hpp"

using namespace midas;
using namespace midas::planner;

namespace {

// Relaxed reachability the plain way, for reference: every operator that does not add `blocked`
// (-1: none) applied until nothing changes.
std::vector<char> reference(const RelaxedTask& r, const std::vector<Word>& state, int task_facts, int blocked) {
  std::vector<char> reached(r.num_facts, 0);
  reached[r.truth] = 1;
  for (int f = 0; f < task_facts; ++f) reached[f] = test(state.data(), f);
  for (bool changed = true; changed;) {
    changed = false;
    for (int o = 0; o < r.num_operators(); ++o) {
      bool adds_blocked = false, applicable = true;
      for (int j = r.eff_begin[o]; j < r.eff_begin[o + 1]; ++j) adds_blocked |= r.eff[j] == blocked;
      for (int j = r.pre_begin[o]; j < r.pre_begin[o + 1]; ++j) applicable &= reached[r.pre[j]] != 0;
      if (adds_blocked || !applicable) continue;
      for (int j = r.eff_begin[o]; j < r.eff_begin[o + 1]; ++j)
        if (!reached[r.eff[j]]) reached[r.eff[j]] = 1, changed = true;
    }
  }
  return reached;
}

// The facts BlockedReach finds, against the reference, blocking every fact in turn.
void expect_same(const RelaxedTask& r, BlockedReach& reach, const std::vector<Word>& state, int task_facts,
                 int& differences) {
  reach.explore(state.data());
  std::vector<char> all = reference(r, state, task_facts, -1);
  for (int f = 0; f < r.num_facts; ++f) differences += reach.reached(f) != (all[f] != 0);
  // Asked in both orders: the answers before and after the lost facts are worked out agree.
  for (int blocked = 0; blocked < r.num_facts; ++blocked) {
    std::vector<char> want = reference(r, state, task_facts, blocked);
    reach.block(blocked);
    for (int f = 0; f < r.num_facts; ++f) differences += reach.reached(f) != (want[f] != 0);
    reach.block(blocked);
    for (int f = r.num_facts - 1; f >= 0; --f) differences += reach.reached(f) != (want[f] != 0);
  }
}

// States along a random walk from the initial state, and random fact sets (not states any plan
// reaches, which the exploration must answer as well).
void check_task(const Task& task, unsigned seed) {
  RelaxedTask r(task);
  BlockedReach reach(r, task.num_facts());
  const int words = (task.num_facts() + 63) / 64;
  std::mt19937 rng(seed);
  std::vector<Word> state(words, 0);
  for (FactId f : task.init) set(state.data(), f);
  int differences = 0, checked = 0;
  for (int step = 0; step < 40; ++step, ++checked) {
    expect_same(r, reach, state, task.num_facts(), differences);
    std::vector<int> applicable;
    for (int o = 0; o < static_cast<int>(task.operators.size()); ++o) {
      const Operator& op = task.operators[o];
      bool ok = true;
      for (FactId f : op.pre) ok &= test(state.data(), f);
      for (FactId f : op.pre_neg) ok &= !test(state.data(), f);
      if (ok) applicable.push_back(o);
    }
    if (applicable.empty()) break;
    const Operator& op = task.operators[applicable[rng() % applicable.size()]];
    for (FactId f : op.del) clear(state.data(), f);
    for (FactId f : op.add) set(state.data(), f);
  }
  for (int sample = 0; sample < 20; ++sample, ++checked) {
    std::vector<Word> random(words, 0);
    for (int f = 0; f < task.num_facts(); ++f)
      if (rng() % 4 == 0) set(random.data(), f);
    expect_same(r, reach, random, task.num_facts(), differences);
  }
  EXPECT_GT(checked, 20);
  EXPECT_EQ(differences, 0);
}

}  // namespace

TEST(BlockedReach, MatchesPlainExplorationOnSam) {
  auto p = fixtures::sam();
  check_task(ground(p.domain, p.problem), 1);
}

TEST(BlockedReach, MatchesPlainExplorationOnGrids) {
  auto one = fixtures::sam_grid(4, 4, {{{3, 3}, {0, 1}}});
  check_task(ground(one.domain, one.problem), 2);
  auto two = fixtures::sam_grid(5, 3, {{{4, 0}, {0, 2}}, {{1, 2}, {4, 2}}});
  check_task(ground(two.domain, two.problem), 3);
}

TEST(BlockedReach, MatchesPlainExplorationOnBlocks) {
  auto p = fixtures::parse_pair(fixtures::kBlocksDomain, fixtures::kSussman);
  check_task(ground(p.domain, p.problem), 4);
}

TEST(BlockedReach, ADiamondOfRoads) {
  // a -> b -> d and a -> c -> d: without the drive into b, d is still reached through c (whichever
  // of b and c first reached it in the whole exploration); without the drives into d, the goal is not.
  const char* problem = R"(
(define (problem diamond) (:domain roads) (:objects a b c d - place)
  (:init (at a) (road a b) (road a c) (road b d) (road c d)
         (= (length a b) 1) (= (length a c) 1) (= (length b d) 1) (= (length c d) 1) (= (total-cost) 0))
  (:goal (at d)) (:metric minimize (total-cost)))
)";
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain, problem);
  Task task = ground(p.domain, p.problem);
  auto fact = [&](const std::string& name) {
    for (int f = 0; f < task.num_facts(); ++f)
      if (task.facts[f] == name) return f;
    ADD_FAILURE() << "no fact " << name;
    return 0;
  };
  RelaxedTask r(task);
  BlockedReach reach(r, task.num_facts());
  std::vector<Word> state((task.num_facts() + 63) / 64, 0);
  for (FactId f : task.init) set(state.data(), f);
  reach.explore(state.data());
  EXPECT_TRUE(reach.reached(r.goal));
  for (const char* side : {"(at b)", "(at c)"}) {
    reach.block(fact(side));
    EXPECT_FALSE(reach.reached(fact(side))) << side;
    EXPECT_TRUE(reach.reached(fact("(at d)"))) << side;
    EXPECT_TRUE(reach.reached(r.goal)) << side;
  }
  reach.block(fact("(at d)"));
  EXPECT_FALSE(reach.reached(fact("(at d)")));
  EXPECT_FALSE(reach.reached(r.goal));
  EXPECT_TRUE(reach.reached(fact("(at b)")));
  EXPECT_TRUE(reach.reached(fact("(at c)")));
  // Blocking a fact of the state keeps it.
  reach.block(fact("(at a)"));
  EXPECT_TRUE(reach.reached(fact("(at a)")));
  EXPECT_TRUE(reach.reached(r.goal));
}
