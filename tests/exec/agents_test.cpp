// Several agents in one executor: within a tick they step by priority (lower first, then as
// declared); the run ends when all have ended; one failing does not stop the others.
#include <gtest/gtest.h>

#include "builder.hpp"
#include "exec/compiled.hpp"

namespace {

using namespace exec_test;
using midas::exec::AgentStatus;
using midas::exec::compile;
using midas::exec::Executor;

using Log = std::vector<std::string>;

// Sequence `name`: ticks states, each recording "<tag><i>" in ON_DO, then a final state.
void counting_sequence(Builder& b, const std::string& name, const std::string& tag, int ticks) {
  b.sequence(name);
  for (int i = 0; i < ticks; ++i) {
    std::string next = i + 1 < ticks ? name + std::to_string(i + 1) : name + "End";
    b.state(name + std::to_string(i), i == 0 ? StateKind::Initial : StateKind::Normal)
        .does(rec(tag + std::to_string(i)))
        .on_condition(call("True"), next);
  }
  b.state(name + "End", StateKind::Final);
}

TEST(Agents, StepInOrderOfPriorityWithinATick) {
  Recorder r;
  Builder b;
  counting_sequence(b, "Slow", "s", 2);
  counting_sequence(b, "Fast", "f", 2);
  counting_sequence(b, "Mid", "m", 2);
  b.agent("Low", "Slow", 3).agent("High", "Fast", 1).agent("Middle", "Mid", 2);
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"f0", "m0", "s0", "f1", "m1", "s1"}));
  ASSERT_EQ(result.agents.size(), 3u);
  EXPECT_EQ(result.agents[0].name, "High");
  EXPECT_EQ(result.agents[2].name, "Low");
  EXPECT_TRUE(result.all_final());
}

TEST(Agents, EqualPrioritiesStepAsDeclared) {
  Recorder r;
  Builder b;
  counting_sequence(b, "One", "a", 1);
  counting_sequence(b, "Two", "b", 1);
  b.agent("Second", "Two", 1).agent("First", "One", 1);
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  ex.run();
  EXPECT_EQ(r.log, (Log{"b0", "a0"}));
}

TEST(Agents, TheRunEndsWhenTheLastAgentEnds) {
  Recorder r;
  Builder b;
  counting_sequence(b, "Short", "s", 2);
  counting_sequence(b, "Long", "l", 5);
  b.agent("Quick", "Short").agent("Patient", "Long");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(result.ticks, 5u);
  EXPECT_EQ(result.agents[0].tick, 2u);  // Quick ended at tick 2 and stepped no more
  EXPECT_EQ(result.agents[1].tick, 5u);
  EXPECT_EQ(std::count_if(r.log.begin(), r.log.end(), [](const std::string& s) { return s[0] == 's'; }), 2);
}

TEST(Agents, TwoAgentsMayRunTheSameSequenceEachInItsOwnState) {
  Recorder r;
  Builder b;
  counting_sequence(b, "Shared", "x", 2);
  b.agent("A", "Shared", 1).agent("B", "Shared", 2);
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  ex.step();  // tick 0
  ex.step();  // tick 1
  EXPECT_EQ(ex.state_of("A"), "Shared1");
  EXPECT_EQ(ex.state_of("B"), "Shared1");
  auto result = ex.run();
  EXPECT_TRUE(result.all_final());
  EXPECT_EQ(r.log, (Log{"x0", "x0", "x1", "x1"}));
}

TEST(Agents, AHigherPriorityAgentsChangesAreSeenInTheSameTick) {
  Recorder r;
  Builder b;
  b.variable("flag", Value(false));
  b.sequence("Writer");
  b.state("W", StateKind::Initial).does(call("Set", {lit("Value", Value(true))}, "flag")).on_condition(call("True"), "WEnd");
  b.state("WEnd", StateKind::Final);
  b.sequence("Reader");
  b.state("R", StateKind::Initial)
      .on_condition(call("Equal", {var("A", "flag"), lit("B", Value(true))}), "Saw")
      .on_condition(call("True"), "Missed");
  b.state("Saw", StateKind::Final);
  b.state("Missed", StateKind::Final);
  for (bool writer_first : {true, false}) {
    Builder copy = b;
    copy.agent("Writer", "Writer", writer_first ? 1 : 2).agent("Reader", "Reader", writer_first ? 2 : 1);
    auto compiled = compile(copy.scenario(), r.registry);
    Executor ex(compiled);
    ex.run();
    EXPECT_EQ(ex.state_of("Reader"), writer_first ? "Saw" : "Missed");
  }
}

TEST(Agents, AnEventRaisedByOneAgentReachesEveryAgentAtTheNextTick) {
  Recorder r;
  r.with_ticks = true;
  Builder b;
  b.sequence("Caller");
  b.state("Call", StateKind::Initial).does(call("RaiseEvent", {lit("Event", "Hello")})).on_condition(call("True"), "CallEnd");
  b.state("CallEnd", StateKind::Final);
  b.sequence("Listener");
  b.state("Listen", StateKind::Initial).on_event("Hello", "Heard", {rec("heard")});
  b.state("Heard", StateKind::Final);
  // The listener steps after the caller within a tick, yet hears it only at the next tick.
  b.agent("Caller", "Caller", 1).agent("Listener", "Listener", 2);
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"2:heard"}));
  EXPECT_TRUE(result.all_final());
}

TEST(Agents, OneFailingAgentDoesNotStopTheOthers) {
  Recorder r;
  Builder b;
  b.variable("zero", Value(std::int64_t{0}));
  b.variable("out", Value(std::int64_t{0}));
  b.sequence("Bad");
  b.state("Divide", StateKind::Initial)
      .does(call("Divide", {lit("A", 1), var("B", "zero")}, "out"))
      .on_condition(call("True"), "BadEnd");
  b.state("BadEnd", StateKind::Final);
  counting_sequence(b, "Good", "g", 3);
  b.agent("Bad", "Bad").agent("Good", "Good");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(result.agents[0].status, AgentStatus::Failed);
  EXPECT_EQ(result.agents[0].error, "state 'Divide', ON_DO handler 'Divide': division by zero");
  EXPECT_EQ(result.agents[1].status, AgentStatus::Final);
  EXPECT_FALSE(result.all_final());
  EXPECT_EQ(result.ticks, 3u);
}

}  // namespace
