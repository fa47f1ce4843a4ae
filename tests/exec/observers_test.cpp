// Observers of a run: any number, added and removed between ticks, each told everything from the
// moment it is added; the progress lines are one of them, beside the trace.
#include <gtest/gtest.h>

#include <sstream>

#include "builder.hpp"
#include "exec/compiled.hpp"
#include "exec/progress_lines.hpp"

namespace {

using namespace exec_test;
using midas::exec::compile;
using midas::exec::Duration;
using midas::exec::Executor;
using midas::exec::ExecutionObserver;

// Records the states entered, tagged with its own name.
struct Entered : ExecutionObserver {
  explicit Entered(std::string tag) : tag(std::move(tag)) {}
  void state_entered(std::string_view, std::string_view state, std::uint64_t tick, Duration) override {
    lines->push_back(tag + ":" + std::string(state) + "@" + std::to_string(tick));
  }
  std::string tag;
  std::vector<std::string>* lines = nullptr;
};

// A -> B -> C -> D, one state a tick.
Scenario chain() {
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial).on_condition(call("True"), "B");
  b.state("B").on_condition(call("True"), "C");
  b.state("C").on_condition(call("True"), "D");
  b.state("D", StateKind::Final);
  return b.agent("Robot", "Main").scenario();
}

TEST(Observers, AreToldInOrderAndFromWhenTheyAreAddedUntilTheyAreRemoved) {
  Recorder r;
  auto compiled = compile(chain(), r.registry);
  std::vector<std::string> lines;
  Entered first("first"), second("second"), late("late");
  first.lines = second.lines = late.lines = &lines;
  midas::exec::ExecOptions options;
  options.observers = {&first};
  Executor ex(compiled, options);
  ex.add_observer(second);
  ASSERT_TRUE(ex.step());  // tick 0: A
  ex.add_observer(late);
  EXPECT_TRUE(ex.remove_observer(first));
  EXPECT_FALSE(ex.remove_observer(first));  // no longer there
  ASSERT_TRUE(ex.step());  // tick 1: B
  EXPECT_TRUE(ex.remove_observer(second));
  ex.run();  // C, D
  EXPECT_EQ(lines, (std::vector<std::string>{"first:A@0", "second:A@0", "second:B@1", "late:B@1", "late:C@2",
                                             "late:D@3"}));
}

TEST(Observers, TheProgressLinesAreAnObserverBesideAnother) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial)
      .entry(call("DisplayMessage", {lit("Message", "hello")}))
      .entry(call("Log", {lit("Message", "noted"), lit("Level", "warning")}))
      .on_condition(call("True"), "B");
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  std::ostringstream out;
  midas::exec::ProgressLines progress(out, false);
  std::vector<std::string> lines;
  Entered other("other");
  other.lines = &lines;
  midas::exec::ExecOptions options;
  options.observers = {&progress, &other};
  Executor(compiled, options).run();
  EXPECT_EQ(out.str(),
            "[tick 0  0.000 s] Robot: -> A\n"
            "[tick 0  0.000 s] Robot: [INFO] hello\n"
            "[tick 0  0.000 s] Robot: log warning: noted\n"
            "[tick 1  0.010 s] Robot: -> B\n"
            "[tick 1  0.010 s] Robot: ends final in B\n");
  EXPECT_EQ(lines, (std::vector<std::string>{"other:A@0", "other:B@1"}));
}

}  // namespace
