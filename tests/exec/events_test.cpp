// Events: delivered at the tick after they are posted or raised, for that one tick, to every agent;
// a state's triggers, events and conditions alike, are checked in declared order.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "builder.hpp"
#include "exec/compiled.hpp"

namespace {

using namespace exec_test;
using midas::exec::AgentStatus;
using midas::exec::ClockKind;
using midas::exec::compile;
using midas::exec::EndReason;
using midas::exec::Executor;
using midas::exec::ExecOptions;
using std::chrono::milliseconds;

using Log = std::vector<std::string>;

// A waits for its triggers; X and Y are final states that say which trigger fired.
Builder choice(bool event_first) {
  Builder b;
  b.sequence("Main");
  auto a = b.state("A", StateKind::Initial);
  if (event_first) {
    a.on_event("Go", "X").on_condition(call("True"), "Y");
  } else {
    a.on_condition(call("True"), "Y").on_event("Go", "X");
  }
  b.state("X", StateKind::Final);
  b.state("Y", StateKind::Final);
  b.agent("Robot", "Main");
  return b;
}

std::string end_state(Builder b, bool post) {
  Recorder r;
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  if (post) ex.post_event("Go");
  return std::string(ex.run().agents.at(0).state);
}

TEST(Events, EventsAndConditionsAreCheckedInDeclaredOrder) {
  EXPECT_EQ(end_state(choice(true), true), "X");   // the event, declared first, waits: it wins
  EXPECT_EQ(end_state(choice(true), false), "Y");  // no event: the condition after it fires
  EXPECT_EQ(end_state(choice(false), true), "Y");  // the condition, declared first, holds: it wins
}

TEST(Events, AnEventPostedBeforeTheRunArrivesAtTickOne) {
  Recorder r;
  r.with_ticks = true;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).on_event("Go", "B", {rec("got Go")});
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  Executor ex(compiled);
  ex.post_event("Go");
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"1:got Go"}));
  EXPECT_TRUE(result.all_final());
}

TEST(Events, AnInternalEventIsDeliveredAtTheNextTick) {
  Recorder r;
  r.with_ticks = true;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).entry(call("RaiseEvent", {lit("Event", "Ready")})).on_event("Ready", "B");
  b.state("B").entry(rec("B.entry")).does(call("RaiseEvent", {lit("Event", "Next")})).on_event("Next", "C");
  b.state("C", StateKind::Final).entry(rec("C.entry"));
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  // Raised at tick 0 (A's entry), fires at tick 1; raised at tick 2 (B's ON_DO), fires at tick 3:
  // B's own trigger does not see an event raised by B's handlers in the same tick.
  EXPECT_EQ(r.log, (Log{"1:B.entry", "3:C.entry"}));
  EXPECT_EQ(result.ticks, 3u);
}

TEST(Events, AnEventLastsOneTickThenIsDropped) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  // Go arrives at tick 1, while A waits only for Other; B, entered at tick 1, waited for Go too
  // late, and ends by the timer instead.
  b.state("A", StateKind::Initial).on_event("Other", "X").on_condition(call("True"), "B");
  b.state("B").on_event("Go", "X").on_condition(call("WaitFor", {lit("Milliseconds", 50)}), "Y");
  b.state("X", StateKind::Final);
  b.state("Y", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  Executor ex(compiled);
  ex.post_event("Go");
  auto result = ex.run();
  EXPECT_EQ(result.agents[0].state, "Y");
}

TEST(Events, TheTriggerDeclaredFirstWinsWhetherItsEventIsInternalOrExternal) {
  for (bool internal_first : {true, false}) {
    Recorder r;
    Builder b;
    b.sequence("Main");
    b.state("Init", StateKind::Initial)
        .entry(call("RaiseEvent", {lit("Event", "Internal")}))
        .on_condition(call("True"), "Wait");
    auto wait = b.state("Wait");
    b.state("ByInternal", StateKind::Final);
    b.state("ByExternal", StateKind::Final);
    // Both events are waiting at tick 2 when Wait checks its triggers.
    wait.entry(call("RaiseEvent", {lit("Event", "Internal")}));
    if (internal_first)
      wait.on_event("Internal", "ByInternal").on_event("External", "ByExternal");
    else
      wait.on_event("External", "ByExternal").on_event("Internal", "ByInternal");
    auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
    Executor ex(compiled);
    ex.schedule_event("External", milliseconds(20));
    auto result = ex.run();
    EXPECT_EQ(result.agents[0].state, internal_first ? "ByInternal" : "ByExternal");
  }
}

TEST(Events, AllStatesAndTheStateEachUseTheirOwnOccurrence) {
  for (int copies : {1, 2}) {
    Recorder r;
    Builder b;
    b.sequence("Main");
    b.state("A", StateKind::Initial).on_event("Ping", "Done", {rec("state")}).on_condition(call("WaitFor", {lit("Milliseconds", 100)}), "Done");
    b.state("Done", StateKind::Final);
    b.all_states().on_event("Ping", "", {rec("all")});
    auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
    Executor ex(compiled);
    for (int i = 0; i < copies; ++i) ex.post_event("Ping");
    ex.run();
    EXPECT_EQ(r.log, (copies == 1 ? Log{"all"} : Log{"all", "state"})) << copies;
  }
}

TEST(Events, AnEventNoTriggerWaitsForIsAcceptedAndIgnored) {
  Recorder r;
  auto compiled = compile(choice(true).scenario(), r.registry);
  Executor ex(compiled);
  ex.post_event("NobodyListens");
  auto result = ex.run();
  EXPECT_EQ(result.agents[0].state, "Y");
  EXPECT_EQ(result.events, 1u);
}

TEST(Events, PostingFromManyThreadsLosesNothing) {
  Recorder r;
  std::atomic<int> seen{0};
  r.registry.add("Seen", {}, [&seen] { ++seen; });
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).on_event("Done", "End");
  b.state("End", StateKind::Final);
  b.all_states().on_event("Ping", "", {call("Seen")});
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  ExecOptions options;
  options.clock = ClockKind::RealTime;
  options.tick_period = milliseconds(1);
  Executor ex(compiled, options);
  constexpr int kThreads = 4, kEach = 50;
  std::vector<std::thread> posters;
  for (int t = 0; t < kThreads; ++t)
    posters.emplace_back([&] {
      for (int i = 0; i < kEach; ++i) {
        ex.post_event("Ping");
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
  std::thread finisher([&] {
    for (auto& p : posters) p.join();
    ex.post_event("Done");
  });
  auto result = ex.run();
  finisher.join();
  // Every posted event was delivered exactly once; some shared a tick, where AllStates' stay
  // trigger fires for one occurrence only.
  EXPECT_EQ(result.events, static_cast<std::uint64_t>(kThreads * kEach + 1));
  EXPECT_GE(seen.load(), 1);
  EXPECT_LE(seen.load(), kThreads * kEach);
  EXPECT_TRUE(result.all_final());
}

TEST(Events, AStopRequestEndsTheRunAndRunsTheExitHandlers) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("Forever", StateKind::Initial).exit(rec("Forever.exit"));
  b.all_states().exit(rec("All.exit"));
  b.state("Never", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  ExecOptions options;
  options.clock = ClockKind::RealTime;
  options.tick_period = milliseconds(1);
  Executor ex(compiled, options);
  std::thread stopper([&] {
    std::this_thread::sleep_for(milliseconds(20));
    ex.request_stop();
  });
  auto result = ex.run();
  stopper.join();
  EXPECT_EQ(result.reason, EndReason::StopRequested);
  EXPECT_EQ(result.agents[0].status, AgentStatus::Stopped);
  EXPECT_EQ(r.log, (Log{"Forever.exit", "All.exit"}));
  EXPECT_FALSE(result.all_final());
}

TEST(Events, AHandlerMayRequestTheStop) {
  Recorder r;
  r.registry.add("Halt", {}, [](midas::exec::CallContext& ctx) { ctx.request_stop(); });
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).does(call("Halt")).does(rec("after halt"));
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(result.reason, EndReason::StopRequested);
  EXPECT_EQ(result.ticks, 1u);  // the tick in which it was asked finishes, then the run ends
  EXPECT_EQ(r.log, (Log{"after halt"}));
}

TEST(Events, TheTickLimitEndsARunThatWouldNotEnd) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).on_event("Never", "B");
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  ExecOptions options;
  options.max_ticks = 25;
  Executor ex(compiled, options);
  auto result = ex.run();
  EXPECT_EQ(result.reason, EndReason::TickLimit);
  EXPECT_EQ(result.ticks, 25u);
  EXPECT_EQ(result.agents[0].status, AgentStatus::Running);
}

TEST(Events, RealTimeTicksFollowTheClock) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).on_condition(call("WaitFor", {lit("Milliseconds", 30)}), "B");
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  ExecOptions options;
  options.clock = ClockKind::RealTime;
  options.tick_period = milliseconds(5);
  Executor ex(compiled, options);
  auto start = std::chrono::steady_clock::now();
  auto result = ex.run();
  auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(result.all_final());
  EXPECT_GE(elapsed, milliseconds(30));  // the timer cannot hold before 30 ms of real time
  EXPECT_GE(result.time, milliseconds(30));
}

}  // namespace
