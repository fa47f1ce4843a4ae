// The order in which handlers run: ON_ENTRY once on arrival, ON_DO at every tick in the state,
// then the triggers; on leaving, the trigger's actions, ON_EXIT, then the next state's ON_ENTRY.
// AllStates runs first at every tick and its transitions preempt the current state.
#include <gtest/gtest.h>

#include "builder.hpp"
#include "exec/compiled.hpp"

namespace {

using namespace exec_test;
using midas::exec::AgentStatus;
using midas::exec::compile;
using midas::exec::Executor;

using Log = std::vector<std::string>;

// TickAtLeast(n): a condition that holds from tick n on.
void add_tick_condition(Recorder& r) {
  r.registry.add("TickAtLeast", {"n"}, [](midas::exec::CallContext& ctx, std::int64_t n) {
    return ctx.tick() >= static_cast<std::uint64_t>(n);
  });
}
HandlerCall tick_at_least(int n) { return call("TickAtLeast", {lit("n", n)}); }

TEST(Order, HandlersRunByCategoryAndInDeclaredOrder) {
  Recorder r;
  r.with_ticks = true;
  add_tick_condition(r);
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial)
      .entry(rec("A.entry1"))
      .entry(rec("A.entry2"))
      .does(rec("A.do1"))
      .does(rec("A.do2"))
      .exit(rec("A.exit1"))
      .exit(rec("A.exit2"))
      .on_condition(tick_at_least(2), "B", {rec("A->B.action1"), rec("A->B.action2")});
  b.state("B", StateKind::Final).entry(rec("B.entry")).does(rec("B.do")).exit(rec("B.exit"));
  b.agent("Robot", "Main");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"0:A.entry1", "0:A.entry2",                     // tick 0: arrival
                        "1:A.do1", "1:A.do2",                           // tick 1: condition false
                        "2:A.do1", "2:A.do2",                           // tick 2: condition true
                        "2:A->B.action1", "2:A->B.action2", "2:A.exit1", "2:A.exit2", "2:B.entry",
                        "2:B.exit"}));  // a final state ends the agent at once: its ON_DO never runs
  EXPECT_TRUE(result.all_final());
  EXPECT_EQ(result.ticks, 2u);
  EXPECT_EQ(result.transitions, 1u);
}

TEST(Order, AllStatesIsEnteredFirstRunsFirstAndIsLeftLast) {
  Recorder r;
  r.with_ticks = true;
  add_tick_condition(r);
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).entry(rec("A.entry")).does(rec("A.do")).exit(rec("A.exit"))
      .on_condition(tick_at_least(1), "B");
  b.state("B", StateKind::Final).entry(rec("B.entry")).exit(rec("B.exit"));
  b.all_states().entry(rec("All.entry")).does(rec("All.do")).exit(rec("All.exit"));
  b.agent("Robot", "Main");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  ex.run();
  EXPECT_EQ(r.log, (Log{"0:All.entry", "0:A.entry", "1:All.do", "1:A.do", "1:A.exit", "1:B.entry", "1:B.exit",
                        "1:All.exit"}));
}

TEST(Order, ASelfTransitionLeavesAndReentersAndAStayTriggerDoesNot) {
  Recorder r;
  add_tick_condition(r);
  Builder b;
  b.variable("n", Value(std::int64_t{0}));
  b.sequence("Main");
  // Ticks 1-2: stay (actions only); ticks 3-4: self transition; tick 5: done.
  b.state("A", StateKind::Initial)
      .entry(rec("A.entry"))
      .exit(rec("A.exit"))
      .on_condition(tick_at_least(5), "Done")
      .on_condition(tick_at_least(3), "A", {rec("self")})
      .on_condition(call("True"), "", {rec("stay")});
  b.state("Done", StateKind::Final);
  b.agent("Robot", "Main");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"A.entry", "stay", "stay", "self", "A.exit", "A.entry", "self", "A.exit", "A.entry",
                        "A.exit"}));
  EXPECT_EQ(result.transitions, 3u);
}

TEST(Order, TheFirstTriggerThatHoldsFiresAndTheOthersAreNotChecked) {
  Recorder r;
  r.registry.add("Check", {"tag", "holds"}, [&r](const std::string& tag, bool holds) {
    r.log.push_back("check " + tag);
    return holds;
  });
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial)
      .on_condition(call("Check", {lit("tag", "first"), lit("holds", Value(false))}), "X")
      .on_condition(call("Check", {lit("tag", "second"), lit("holds", Value(true))}), "Y")
      .on_condition(call("Check", {lit("tag", "third"), lit("holds", Value(true))}), "X");
  b.state("X", StateKind::Final).entry(rec("X"));
  b.state("Y", StateKind::Final).entry(rec("Y"));
  b.agent("Robot", "Main");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  ex.run();
  EXPECT_EQ(r.log, (Log{"check first", "check second", "Y"}));
}

TEST(AllStates, ItsTransitionPreemptsTheCurrentState) {
  Recorder r;
  r.with_ticks = true;
  add_tick_condition(r);
  Builder b;
  b.sequence("Main");
  // Work would finish at tick 3 but the emergency catcher fires at tick 2, before Work's ON_DO
  // and before Work's own trigger, which holds at that tick too.
  b.state("Work", StateKind::Initial)
      .does(rec("Work.do"))
      .exit(rec("Work.exit"))
      .on_condition(tick_at_least(2), "Done", {rec("Work.done")});
  b.state("Done", StateKind::Final);
  b.state("Emergency", StateKind::Final).entry(rec("Emergency.entry"));
  b.all_states().does(rec("All.do")).on_condition(tick_at_least(2), "Emergency", {rec("All.catch")});
  b.agent("Robot", "Main");
  auto compiled = compile(b.scenario(), r.registry);
  Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"1:All.do", "1:Work.do", "2:All.do", "2:All.catch", "2:Work.exit", "2:Emergency.entry"}));
  ASSERT_EQ(result.agents.size(), 1u);
  EXPECT_EQ(result.agents[0].state, "Emergency");
  EXPECT_EQ(result.agents[0].status, AgentStatus::Final);
}

TEST(AllStates, ItsEventCatcherWorksFromAnyState) {
  for (int at = 1; at <= 3; ++at) {
    Recorder r;
    Builder b;
    b.sequence("Main");
    b.state("S1", StateKind::Initial).on_condition(call("True"), "S2");
    b.state("S2").on_condition(call("True"), "S3");
    b.state("S3").on_condition(call("True"), "S4");
    b.state("S4", StateKind::Final);
    b.state("Stopped", StateKind::Final);
    b.all_states().on_event("EmergencyStop", "Stopped", {call("Rec", {var("tag", "where")})});
    b.variable("where", Value(std::string("?")));
    b.edit("S1").get().on_exit.push_back(call("Set", {lit("Value", "left S1")}, "where"));
    auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
    Executor ex(compiled);
    ex.schedule_event("EmergencyStop", std::chrono::milliseconds(10) * at);  // tick `at`
    auto result = ex.run();
    // Tick 1 catches it in S1; tick 2 in S2; tick 3 in S3: always before the state's own trigger.
    EXPECT_EQ(result.agents[0].state, "Stopped") << at;
    EXPECT_EQ(result.ticks, static_cast<std::uint64_t>(at));
  }
}

TEST(AllStates, AStayTriggerThereDoesNotPreempt) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).does(rec("A.do")).on_condition(call("True"), "B");
  b.state("B", StateKind::Final);
  b.all_states().on_condition(call("True"), "", {rec("All.watch")});
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  Executor ex(compiled);
  ex.run();
  EXPECT_EQ(r.log, (Log{"All.watch", "A.do"}));
}

}  // namespace
