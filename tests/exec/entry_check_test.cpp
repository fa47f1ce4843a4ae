// The entry check (ExecOptions::entry_check): asked before every state an agent would enter; a
// refusal ends the agent where it is, refused, with the reason, and the refused state's handlers
// never run. The supervisor's precondition checks stand on this.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "builder.hpp"
#include "exec/compiled.hpp"
#include "exec/trace_reader.hpp"

namespace {

using namespace exec_test;
using midas::exec::AgentStatus;
using midas::exec::compile;
using midas::exec::ExecOptions;
using midas::exec::Executor;

using Log = std::vector<std::string>;

// A -> B -> C (final), each on the event of its name; AllStates records its entry and exit.
midas::scenario::Scenario chain() {
  Builder b;
  b.sequence("Main");
  b.all_states().entry(rec("All.entry")).exit(rec("All.exit"));
  b.state("A", StateKind::Initial).entry(rec("A.entry")).exit(rec("A.exit")).on_event("ToB", "B", {rec("A->B")});
  b.state("B").entry(rec("B.entry")).exit(rec("B.exit")).on_event("ToC", "C");
  b.state("C", StateKind::Final).entry(rec("C.entry"));
  b.agent("Robot", "Main");
  return b.scenario();
}

TEST(EntryCheck, ARefusedStateIsNeverEnteredAndTheAgentEndsWhereItIs) {
  Recorder r;
  auto compiled = compile(chain(), r.registry);
  Log asked;
  ExecOptions options;
  options.entry_check = [&](std::string_view agent, std::string_view state) -> std::string {
    asked.push_back(std::string(agent) + ":" + std::string(state));
    return state == "B" ? "the door is closed" : "";
  };
  Executor ex(compiled, options);
  ex.schedule_event("ToB", std::chrono::milliseconds(10));
  auto result = ex.run();
  EXPECT_EQ(asked, (Log{"Robot:A", "Robot:B"}));
  // The trigger's actions ran (they come before the transition), A was left, B never entered.
  EXPECT_EQ(r.log, (Log{"All.entry", "A.entry", "A->B", "A.exit", "All.exit"}));
  ASSERT_EQ(result.agents.size(), 1u);
  EXPECT_EQ(result.agents[0].status, AgentStatus::Refused);
  EXPECT_EQ(result.agents[0].state, "A");
  EXPECT_EQ(result.agents[0].refused, "B");
  EXPECT_EQ(result.agents[0].error, "the door is closed");
  EXPECT_FALSE(result.all_final());
  EXPECT_EQ(result.transitions, 0u);
}

TEST(EntryCheck, AnEmptyAnswerLetsEveryStateIn) {
  Recorder r;
  auto compiled = compile(chain(), r.registry);
  int asked = 0;
  ExecOptions options;
  options.entry_check = [&](std::string_view, std::string_view) { return ++asked, std::string(); };
  Executor ex(compiled, options);
  ex.schedule_event("ToB", std::chrono::milliseconds(10));
  ex.schedule_event("ToC", std::chrono::milliseconds(20));
  auto result = ex.run();
  EXPECT_TRUE(result.all_final());
  EXPECT_EQ(asked, 3);  // A, B and the final C
  EXPECT_EQ(r.log, (Log{"All.entry", "A.entry", "A->B", "A.exit", "B.entry", "B.exit", "C.entry", "All.exit"}));
}

TEST(EntryCheck, TheInitialStateCanBeRefused) {
  Recorder r;
  auto compiled = compile(chain(), r.registry);
  ExecOptions options;
  options.entry_check = [](std::string_view, std::string_view state) {
    return state == "A" ? std::string("not yet") : std::string();
  };
  Executor ex(compiled, options);
  auto result = ex.run();
  EXPECT_EQ(r.log, (Log{"All.entry", "All.exit"}));
  EXPECT_EQ(result.agents[0].status, AgentStatus::Refused);
  EXPECT_EQ(result.agents[0].state, "");
  EXPECT_EQ(result.agents[0].refused, "A");
  EXPECT_EQ(result.ticks, 0u);
}

TEST(EntryCheck, TheRefusalIsInTheTrace) {
  Recorder r;
  auto compiled = compile(chain(), r.registry);
  std::string path =
      (std::filesystem::temp_directory_path() / ("midas-entry-" + std::to_string(::getpid()) + ".jsonl")).string();
  ExecOptions options;
  options.trace_path = path;
  options.entry_check = [](std::string_view, std::string_view state) {
    return state == "B" ? std::string("the door is closed") : std::string();
  };
  {
    Executor ex(compiled, options);
    ex.schedule_event("ToB", std::chrono::milliseconds(10));
    ex.run();
  }
  auto trace = midas::exec::read_trace_file(path);
  std::filesystem::remove(path);
  const midas::exec::TraceLine* refused = nullptr;
  const midas::exec::TraceLine* end = nullptr;
  for (const auto& l : trace.lines) {
    if (l.kind == "refused") refused = &l;
    if (l.kind == "agent_end") end = &l;
  }
  ASSERT_NE(refused, nullptr);
  EXPECT_EQ(refused->text("state"), "A");
  EXPECT_EQ(refused->text("refused"), "B");
  EXPECT_EQ(refused->text("reason"), "the door is closed");
  std::string printed = midas::exec::format_trace_line(*refused);
  EXPECT_NE(printed.find("may not enter B: the door is closed"), std::string::npos) << printed;
  ASSERT_NE(end, nullptr);
  EXPECT_EQ(end->text("status"), "refused");
}

}  // namespace
