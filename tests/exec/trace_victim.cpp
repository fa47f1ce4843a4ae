// Runs an endless scenario with a trace until it is killed: exec_trace_victim TRACE_FILE.
// The trace test kills it with SIGKILL in the middle of the run and reads what it left.
#include <cstdio>
#include <string>

#include "exec/compiled.hpp"
#include "exec/executor.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: exec_trace_victim TRACE_FILE\n");
    return 2;
  }
  using namespace midas::scenario;
  Scenario s;
  s.name = "endless";
  s.variables.push_back({"n", ValueType::Integer, Value(std::int64_t{0}), false, {}});
  Sequence seq;
  seq.name = "Loop";
  for (const char* name : {"Ping", "Pong"}) {
    State st;
    st.name = name;
    st.kind = std::string(name) == "Ping" ? StateKind::Initial : StateKind::Normal;
    HandlerCall add;
    add.handler = "Add";
    add.args = {{"A", Argument::Kind::Variable, {}, "n"}, {"B", Argument::Kind::Literal, Value(std::int64_t{1}), ""}};
    add.result = "n";
    st.on_entry.push_back(add);
    HandlerCall msg;
    msg.handler = "Log";
    msg.args = {{"Message", Argument::Kind::Literal, Value(std::string("a \"quoted\" line\nwith a break")), ""}};
    st.on_do.push_back(msg);
    Trigger t;
    t.kind = Trigger::Kind::Condition;
    t.condition.handler = "True";
    t.next_state = std::string(name) == "Ping" ? "Pong" : "Ping";
    st.triggers.push_back(t);
    seq.states.push_back(st);
  }
  s.sequences.push_back(seq);
  s.agents.push_back({"Looper", "Loop", 1, {}});
  auto compiled = midas::exec::compile(s, midas::exec::HandlerRegistry::with_builtins());
  midas::exec::ExecOptions options;
  options.trace_path = argv[1];
  midas::exec::Executor ex(compiled, options);
  ex.run();  // never ends by itself
  return 1;
}
