#pragma once
// The seed's Table 2 plan carried out by the executor on a robot, in process (SimRobot) or over
// the broker (RemoteRobot), as `midas run` does: translate with examples/sam/handlers.yaml, bind
// the SAM handlers, compile, then step the executor and advance the robot tick by tick.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/files.hpp"
#include "exec/compiled.hpp"
#include "exec/executor.hpp"
#include "plan/plan_io.hpp"
#include "robot/command_handlers.hpp"
#include "robot/sim_robot.hpp"
#include "../support/sam_robot.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"
#include "../support/sam_facts.hpp"

namespace midas::mqtt::testing {

inline std::string example(const std::string& name) { return std::string(MIDAS_SOURCE_DIR) + "/examples/sam/" + name; }

inline scenario::Scenario table2_scenario() {
  std::string plan_file = example("plan-table2.txt");
  plan::Plan plan = plan::read_plan(read_file(plan_file), plan_file);
  std::string lib_file = example("handlers.yaml");
  translate::HandlerLibrary library = translate::read_handler_library(read_file(lib_file), lib_file);
  return translate::translate(plan, library, plan_file);
}

struct Outcome {
  std::vector<std::string> states;  // "agent:state@ms", in order
  std::vector<std::string> facts;   // the world's PDDL facts at the end
  std::vector<std::string> events;  // the events' names, in order
  exec::RunResult result;
  std::string failure;              // RunObserver::failure_report()
  std::string final_state() const { return result.agents.empty() ? "" : result.agents.front().state; }
};

// Whether the last command sent to `component` has that verb and no event has answered it yet:
// the action is in progress (through the broker, the executor's copy of the world is updated
// only at the ticks sent, so a test cannot watch it move).
inline bool carrying_out(const robot::CommandPort& robot, const std::string& component, const std::string& verb) {
  const auto& commands = robot.commands();
  for (auto c = commands.rbegin(); c != commands.rend(); ++c) {
    if (c->command.component != component) continue;
    if (c->command.verb != verb) return false;
    for (const auto& e : robot.events())
      if (e.event.request_id == c->command.request_id) return false;
    return true;
  }
  return false;
}

// Runs the scenario on `robot` (SimRobot or RemoteRobot); `after_tick(executor)` runs after each
// tick, for a test's mischief.
template <class Robot>
Outcome run_scenario(const scenario::Scenario& sc, Robot& robot,
                     const std::function<void(exec::Executor&)>& after_tick = {}) {
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  robot::register_command_handlers(handlers, midas::testing::sam_robot(), robot);
  exec::CompiledScenario compiled = exec::compile(sc, handlers);
  robot::RunObserver observer(robot, "PlanFailed", &midas::testing::sam_robot());
  exec::ExecOptions options;
  options.max_ticks = 100000;  // 1000 s simulated
  options.observers = {&observer};
  exec::Executor executor(compiled, options);
  robot.connect(executor);
  while (executor.step()) {
    robot.advance(executor.now());
    if (after_tick) after_tick(executor);
  }
  Outcome out;
  out.result = executor.result();
  for (const auto& v : observer.visits())
    out.states.push_back(v.agent + ":" + v.state + "@" +
                         std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(v.at).count()));
  out.facts = midas::testing::sam_facts(robot.state());
  for (const auto& e : robot.events()) out.events.push_back(e.event.name);
  out.failure = observer.failure_report();
  return out;
}

}  // namespace midas::mqtt::testing
