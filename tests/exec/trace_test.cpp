// The JSON Lines trace: what it records, how it reads back and prints, and that a process killed
// in the middle of a run leaves only whole lines.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "builder.hpp"
#include "common/diagnostic.hpp"
#include "exec/compiled.hpp"
#include "exec/trace_reader.hpp"

namespace {

using namespace exec_test;
using midas::exec::compile;
using midas::exec::Executor;
using midas::exec::ExecOptions;
using midas::exec::format_trace_line;
using midas::exec::read_trace;
using midas::exec::read_trace_file;
using nlohmann::json;

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("midas-exec-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::vector<json> json_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<json> out;
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

class TraceContents : public ::testing::Test {
 protected:
  void SetUp() override {
    Builder b;
    b.variable("count", Value(std::int64_t{0}));
    b.sequence("Main");
    b.state("A", StateKind::Initial)
        .entry(call("Add", {var("A", "count"), lit("B", 2)}, "count"))
        .on_event("Go", "B", {call("DisplayMessage", {lit("Message", "bye \"now\"")})});
    b.state("B", StateKind::Final).entry(call("Log", {lit("Message", "done")}));
    b.agent("Robot", "Main");
    auto compiled = compile(b.scenario(), r.registry);
    ExecOptions options;
    options.trace_path = path;
    Executor ex(compiled, options);
    ex.schedule_event("Go", std::chrono::milliseconds(10));
    ex.post_event("Unheard");
    result = ex.run();
    lines = json_lines(path);
  }
  void TearDown() override { std::remove(path.c_str()); }

  Recorder r;
  std::string path = temp_path("contents.jsonl");
  midas::exec::RunResult result;
  std::vector<json> lines;
};

TEST_F(TraceContents, RecordsEveryStepInOrder) {
  std::vector<std::string> kinds;
  for (const auto& l : lines) kinds.push_back(l.at("kind"));
  EXPECT_EQ(kinds, (std::vector<std::string>{"run_start", "transition", "call", "set",  // tick 0
                                             "event", "event", "trigger", "display", "call",  // tick 1
                                             "transition", "log", "call", "agent_end", "run_end"}))
      << [&] {
           std::string all;
           for (const auto& l : lines) all += l.dump() + "\n";
           return all;
         }();
}

TEST_F(TraceContents, EachLineHasItsTickAndTime) {
  for (const auto& l : lines) {
    ASSERT_TRUE(l.contains("tick")) << l.dump();
    ASSERT_TRUE(l.contains("time")) << l.dump();
  }
  EXPECT_EQ(lines.front()["tick"], 0);
  EXPECT_EQ(lines.back()["tick"], 1);
  EXPECT_DOUBLE_EQ(lines.back()["time"].get<double>(), 0.01);
}

TEST_F(TraceContents, RecordsCallsWithArgumentsResultAndVariable) {
  const json& start = lines[0];
  EXPECT_EQ(start["scenario"], "test");
  EXPECT_EQ(start["clock"], "simulated");
  EXPECT_EQ(start["agents"][0]["name"], "Robot");
  EXPECT_EQ(lines[1]["to"], "A");
  EXPECT_TRUE(lines[1]["from"].is_null());
  const json& add = lines[2];
  EXPECT_EQ(add["agent"], "Robot");
  EXPECT_EQ(add["state"], "A");
  EXPECT_EQ(add["category"], "ON_ENTRY");
  EXPECT_EQ(add["handler"], "Add");
  EXPECT_EQ(add["args"], json({{"A", 0}, {"B", 2}}));
  EXPECT_EQ(add["result"], 2);
  EXPECT_EQ(add["into"], "count");
  const json& set = lines[3];
  EXPECT_EQ(set["variable"], "count");
  EXPECT_EQ(set["value"], 2);
  EXPECT_EQ(set["previous"], 0);
}

TEST_F(TraceContents, RecordsEventsTriggersTransitionsAndTheEnd) {
  // Internal events first, then external in the order posted, then scheduled ones.
  EXPECT_EQ(lines[4]["name"], "Unheard");
  EXPECT_EQ(lines[4]["source"], "external");
  EXPECT_EQ(lines[4]["awaited"], false);
  EXPECT_EQ(lines[5]["name"], "Go");
  EXPECT_FALSE(lines[5].contains("awaited"));
  const json& trig = lines[6];
  EXPECT_EQ(trig["on"], "event");
  EXPECT_EQ(trig["event"], "Go");
  EXPECT_EQ(trig["next"], "B");
  EXPECT_EQ(lines[7]["message"], "bye \"now\"");  // written by the handler, before its call line
  EXPECT_EQ(lines[8]["category"], "action");
  EXPECT_EQ(lines[8]["args"]["Type"], "INFO");   // the default, filled in
  const json& tr = lines[9];
  EXPECT_EQ(tr["from"], "A");
  EXPECT_EQ(tr["to"], "B");
  EXPECT_EQ(lines[12]["status"], "final");
  EXPECT_EQ(lines[13]["reason"], "all agents ended");
  EXPECT_EQ(lines[13]["all_final"], true);
  EXPECT_TRUE(result.trace_error.empty());
}

TEST_F(TraceContents, ReadsBackAndPrintsReadably) {
  auto trace = read_trace_file(path);
  ASSERT_EQ(trace.lines.size(), lines.size());
  EXPECT_FALSE(trace.truncated);
  EXPECT_EQ(trace.lines[2].kind, "call");
  EXPECT_EQ(trace.lines[2].text("handler"), "Add");
  std::vector<std::string> printed;
  for (const auto& l : trace.lines) printed.push_back(format_trace_line(l));
  auto has = [&](std::size_t i, const std::string& part) {
    EXPECT_NE(printed[i].find(part), std::string::npos) << printed[i];
  };
  has(0, "run of scenario \"test\", simulated clock");
  has(1, "Robot  starts in A");
  has(2, "A ON_ENTRY Add(A=0, B=2) = 2 -> $count");
  has(3, "$count = 2 (was 0)");
  has(4, "event Unheard (external, awaited by no trigger)");
  has(6, "A fires on event Go, to B");
  has(7, "[INFO] bye \"now\"");
  has(9, "A -> B");
  has(10, "log info: done");
  has(12, "ends final in B");
  has(13, "run ended: all agents ended, 1 transitions");
  EXPECT_EQ(printed[2].substr(0, 20), "      0     0.000 s ");
}

TEST(TraceReader, RefusesALineThatIsNotARecordNamingFileLineAndColumn) {
  const std::string good = R"({"tick":0,"time":0,"kind":"run_start"})";
  struct Case {
    std::string line;
    std::string message;
  };
  for (const Case& c : {Case{"{\"tick\":0,\"time\":0,", "not a JSON trace record"},
                        Case{"[1,2]", "a trace record is a JSON object"},
                        Case{R"({"time":0,"kind":"x"})", "without a \"tick\""},
                        Case{R"({"tick":-1,"time":0,"kind":"x"})", "without a \"tick\""},
                        Case{R"({"tick":1,"kind":"x"})", "without a \"time\""},
                        Case{R"({"tick":1,"time":0})", "without a \"kind\""},
                        Case{std::string(100, '[') + std::string(100, ']'), "nested too deeply"}}) {
    try {
      read_trace(good + "\n" + c.line + "\n" + good + "\n", "run.jsonl");
      ADD_FAILURE() << "accepted " << c.line;
    } catch (const midas::InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics()[0].where.file, "run.jsonl");
      EXPECT_EQ(e.diagnostics()[0].where.line, 2);
      EXPECT_GT(e.diagnostics()[0].where.column, 0);
      EXPECT_NE(e.diagnostics()[0].message.find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(TraceReader, ToleratesAnUnfinishedLastLine) {
  auto trace = read_trace("{\"tick\":0,\"time\":0,\"kind\":\"a\"}\n{\"tick\":1,\"ti", "run.jsonl");
  EXPECT_EQ(trace.lines.size(), 1u);
  EXPECT_TRUE(trace.truncated);
  auto whole = read_trace("{\"tick\":0,\"time\":0,\"kind\":\"a\"}", "run.jsonl");
  EXPECT_EQ(whole.lines.size(), 1u);
  EXPECT_FALSE(whole.truncated);
}

TEST(TraceWriter, KeepsEveryLineValidJsonWhateverTheStrings) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  std::string nasty = "tab\there \x01 ctl, bad utf-8 \xff\xfe, good utf-8 \xc3\xa9, quote \" backslash \\";
  b.state("A", StateKind::Initial).entry(call("Log", {lit("Message", nasty.c_str())})).on_condition(call("True"), "B");
  b.state("B", StateKind::Final);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  std::string path = temp_path("nasty.jsonl");
  ExecOptions options;
  options.trace_path = path;
  {
    Executor ex(compiled, options);
    ex.run();
  }
  auto lines = json_lines(path);  // throws if any line is not JSON
  bool found = false;
  for (const auto& l : lines)
    if (l["kind"] == "log") {
      found = true;
      std::string m = l["message"];
      EXPECT_NE(m.find("tab\there \x01 ctl"), std::string::npos);
      EXPECT_NE(m.find("\xc3\xa9"), std::string::npos);
      EXPECT_NE(m.find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD for each bad byte
    }
  EXPECT_TRUE(found);
  std::remove(path.c_str());
}

TEST(TraceWriter, RefusesAFileItCannotCreate) {
  Recorder r;
  Builder b;
  b.sequence("Main");
  b.state("A", StateKind::Initial);
  auto compiled = compile(b.agent("Robot", "Main").scenario(), r.registry);
  ExecOptions options;
  options.trace_path = "/nonexistent-dir/trace.jsonl";
  EXPECT_THROW(Executor(compiled, options), std::runtime_error);
}

std::uintmax_t file_size(const std::string& path) {
  std::error_code ec;
  auto n = std::filesystem::file_size(path, ec);
  return ec ? 0 : n;
}

// Starts `argv`, waits until `path` has grown past `bytes`, then kills the process with SIGKILL.
void run_and_kill(const std::vector<std::string>& argv, const std::string& path, std::uintmax_t bytes) {
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  // Up to a minute: on a loaded machine the victim may take long to start writing.
  for (int i = 0; i < 12000 && file_size(path) < bytes; ++i) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) FAIL() << argv[0] << " ended by itself, status " << status;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
}

void expect_whole_lines(const std::string& path, std::size_t at_least) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  std::string text = all.str();
  ASSERT_FALSE(text.empty());
  // One write() per line: every line but the last is whole. The last may be cut, since the
  // kernel can end a write to a file at a page boundary when SIGKILL arrives; the reader then
  // says the trace is truncated instead of failing.
  auto trace = read_trace(text, path);  // throws on any line but the last that does not parse
  EXPECT_GE(trace.lines.size(), at_least);
  EXPECT_EQ(trace.lines.front().kind, "run_start");
  // The lines follow each other without a gap: ticks never decrease.
  for (std::size_t i = 1; i < trace.lines.size(); ++i) ASSERT_GE(trace.lines[i].tick, trace.lines[i - 1].tick);
}

TEST(TraceSurvival, AKilledExecutorLeavesWholeLinesButTheLast) {
  std::string path = temp_path("killed.jsonl");
  run_and_kill({EXEC_TRACE_VICTIM, path}, path, 256 * 1024);
  expect_whole_lines(path, 1000);
  std::remove(path.c_str());
}

TEST(TraceSurvival, AKilledMidasExecLeavesWholeLinesButTheLast) {
  std::string xml = temp_path("endless.xml");
  {
    std::ofstream out(xml);
    out << R"(<Model_Xml xmlns="http://www.Root.com/schema"><IsenPropertiesSet xmlns="">
  <variable name="n" type="integer" contents="0"/>
  <sequence name="Loop">
    <state name="Ping" type="INITIAL_STATE">
      <on_entry><action>$n = Add(A=$n, B=1)</action></on_entry>
      <on_condition><condition>True()</condition><transition next_state="Pong"/></on_condition>
    </state>
    <state name="Pong" type="NORMAL_STATE">
      <on_do><action>Log(Message="pong")</action></on_do>
      <on_condition><condition>True()</condition><transition next_state="Ping"/></on_condition>
    </state>
  </sequence>
  <agent name="Looper" start_sequence="Loop"/>
</IsenPropertiesSet></Model_Xml>
)";
  }
  std::string path = temp_path("killed-cli.jsonl");
  run_and_kill({MIDAS_BINARY, "exec", xml, "--trace", path, "--max-ticks", "0"}, path, 256 * 1024);
  expect_whole_lines(path, 1000);
  std::remove(path.c_str());
  std::remove(xml.c_str());
}

}  // namespace
