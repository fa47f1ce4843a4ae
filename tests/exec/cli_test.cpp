// `midas exec` and `midas trace` as a user runs them: output, exit status, errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Outcome {
  int status = -1;
  std::string output;  // stdout and stderr
};

Outcome midas(const std::string& args) {
  Outcome r;
  std::string command = std::string(MIDAS_BINARY) + " " + args + " 2>&1";
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  int status = ::pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("midas-cli-" + std::to_string(::getpid()) + "-" + name)).string();
}

TEST(ExecCommand, RunsToTheFinalStateAndSaysSo) {
  Outcome r = midas("exec tests/data/exec/pick.xml --event Go@100");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(count(r.output, ": -> "), 3u) << r.output;  // one line per state entered
  EXPECT_NE(r.output.find("[tick 0  0.000 s] Picker: -> Count"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[tick 3  0.030 s] Picker: -> Wait"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[tick 10  0.100 s] Picker: -> Done"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[INFO] counted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Picker: final in state Done at tick 10"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("every agent reached a final state"), std::string::npos) << r.output;
}

TEST(ExecCommand, FailsWhenAnAgentDoesNotReachAFinalState) {
  Outcome r = midas("exec tests/data/exec/pick.xml --max-ticks 50");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("tick limit reached"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Picker: running in state Wait at tick 50"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not every agent reached a final state"), std::string::npos) << r.output;
}

TEST(ExecCommand, RunsOnTheRealTimeClock) {
  // Whenever it arrives, AllStates catches Emergency: the outcome does not depend on timing.
  Outcome r = midas("exec tests/data/exec/pick.xml --realtime --tick-ms 2 --event Emergency@10 --max-ticks 5000");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("of real time"), std::string::npos) << r.output;
}

TEST(ExecCommand, RefusesAScenarioItsHandlersCannotRunListingEveryProblem) {
  Outcome r = midas("exec tests/data/exec/refused.xml");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(count(r.output, "error: "), 3u) << r.output;
  EXPECT_NE(r.output.find("tests/data/exec/refused.xml:9:27: error: state 'Start', ON_ENTRY handler 'DisplayMesage': "
                          "unknown handler; did you mean 'DisplayMessage'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("refused.xml:10:24: error: state 'Start', ON_DO handler 'Add': result is INTEGER but "
                          "variable $name is STRING"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("refused.xml:12:22: error: state 'Start', condition 'Less': argument 'A' expects INTEGER, "
                          "got $name (STRING)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("-> Start"), std::string::npos) << "nothing may run";
}

TEST(ExecCommand, StubsLetAScenarioWithUnknownHandlersRun) {
  Outcome r = midas("exec examples/sam/table3.xml --stub-unknown --event event2@10 --event event3@20 --event event4@30 "
                "--event event8@40 --event event9@50");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("log stub: CommandGripperOpen(GripperAction=\"SOPEN_GRIPPER_FULL\")"), std::string::npos)
      << r.output;
  Outcome refused = midas("exec examples/sam/table3.xml");
  EXPECT_EQ(refused.status, 2) << refused.output;
}

TEST(ExecCommand, RefusesBadOptionsAndMissingFiles) {
  EXPECT_EQ(midas("exec tests/data/exec/no-such-file.xml").status, 2);
  EXPECT_EQ(midas("exec").status, 2);
  EXPECT_EQ(midas("exec tests/data/exec/pick.xml --tick-ms 0").status, 2);
  EXPECT_EQ(midas("exec tests/data/exec/pick.xml --event @5").status, 2);
  EXPECT_EQ(midas("exec tests/data/exec/pick.xml --event Go@soon").status, 2);
  Outcome list = midas("exec --handlers");
  EXPECT_EQ(list.status, 0);
  EXPECT_NE(list.output.find("WaitFor(Milliseconds: INTEGER) -> BOOLEAN"), std::string::npos) << list.output;
}

TEST(TraceCommand, PrintsTheTraceOfARun) {
  std::string trace = temp_path("run.jsonl");
  Outcome r = midas("exec tests/data/exec/pick.xml --event Go@100 --trace " + trace);
  ASSERT_EQ(r.status, 0) << r.output;
  Outcome printed = midas("trace " + trace);
  EXPECT_EQ(printed.status, 0) << printed.output;
  EXPECT_NE(printed.output.find("Picker  Count ON_DO Add(A=0, B=1) = 1 -> $n"), std::string::npos) << printed.output;
  EXPECT_NE(printed.output.find("event Go (external)"), std::string::npos) << printed.output;
  EXPECT_NE(printed.output.find("Picker  Wait -> Done"), std::string::npos) << printed.output;
  Outcome transitions = midas("trace " + trace + " --kind transition");
  EXPECT_EQ(count(transitions.output, "\n"), 3u) << transitions.output;
  std::filesystem::remove(trace);
}

TEST(TraceCommand, RefusesAFileThatIsNotATrace) {
  std::string bad = temp_path("bad.jsonl");
  {
    std::ofstream out(bad);
    out << "{\"tick\":0,\"time\":0,\"kind\":\"run_start\"}\nnot json\n";
  }
  Outcome r = midas("trace " + bad);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ":2:"), std::string::npos) << r.output;
  std::filesystem::remove(bad);
}

}  // namespace
