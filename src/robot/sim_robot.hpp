#pragma once
// A simulated robot: the ground truth, one generic simulated component for each component of the
// robot description (its `simulation` kind, docs/robot.md), the faults, and the wiring to the
// executor. `midas run` uses it like this:
//
//   midas::world::RoutePlanner planner(world);
//   midas::robot::SimRobot robot(description, world, planner);     // robot.yaml, world.yaml
//   robot.add_faults(midas::robot::parse_faults(fault_texts, world, {"--fault", 0, 0}, &description));
//   auto handlers = midas::exec::HandlerRegistry::with_builtins();
//   midas::robot::register_command_handlers(handlers, description, robot, objects);  // command_handlers.hpp
//   auto compiled = midas::exec::compile(scenario, handlers);
//   midas::robot::RunObserver observer(robot);                      // display + report
//   midas::exec::Executor executor(compiled, {.observers = {&observer, &progress}, ...});
//   robot.connect(executor);                                         // events -> post_event
//   while (executor.step()) robot.advance(executor.now());
//   robot.world().where("keys");                         // "in the shelf (at w2)"
//   observer.failure_report();                                       // when it failed
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "exec/executor.hpp"
#include "robot/command_port.hpp"
#include "robot/component.hpp"
#include "robot/description.hpp"
#include "robot/faults.hpp"
#include "robot/sim_components.hpp"
#include "robot/sim_world.hpp"
#include "world/route.hpp"

namespace midas::robot {

class SimRobot : public CommandPort {
 public:
  // `world` (and `routes`' planner) must outlive the robot; the description is copied. Throws
  // InputError with every problem of the description's simulation keys (check_simulation).
  // Without `approaches` the base cannot move closer to an item out of the arm's reach.
  SimRobot(const RobotDescription& description, const world::World& world, RouteFn routes, SimTimings timings = {},
           ApproachFn approaches = {});
  SimRobot(const RobotDescription& description, const world::World& world, const world::RoutePlanner& planner,
           SimTimings timings = {})
      : SimRobot(
            description, world,
            [&planner](world::Point2 a, world::Point2 b, const std::set<std::string>& closed) {
              return planner.route(a, b, closed);
            },
            timings,
            [&planner](world::Point2 from, world::Point2 target, double within, const std::set<std::string>& closed) {
              return planner.approach(from, target, within, closed);
            }) {}
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  // Every event from now on is also posted to the executor (by name; the fields stay in events()).
  void connect(exec::Executor& executor);
  // Or to any sink (an MQTT bridge, a test).
  void connect(EventSink sink) override { forward_ = std::move(sink); }

  // Sends a command to its component; returns its request id (1, 2, ...). Throws CommandError for
  // an unknown component or a malformed command.
  std::uint64_t send(Command c) override;
  std::uint64_t send(std::string component, std::string verb, Fields args = {});

  // Once per tick, after the executor's step, with its time: applies the faults that are due, then
  // advances every component, in the description's order. True when the ground truth changed
  // since the previous advance (for a viewer: redraw).
  bool advance(Duration now) override;

  // Thread-safe (a web request, a signal handler's flag): the person presses the emergency stop.
  // The description's emergency event is sent at the next advance, as from the robot's stop button.
  void press_emergency_stop() { emergency_pressed_.store(true); }
  // The component that receives the commands for `name` (nullptr for none).
  Component* component(std::string_view name);

  // The time of the last advance, or, once connected to an executor, the executor's time (so that
  // commands sent during a tick are stamped with it).
  Duration now() const override;

  // Faults take effect at the first advance at or after their time.
  void add_fault(Fault f);
  void add_faults(const std::vector<Fault>& faults);
  const std::vector<AppliedFault>& applied_faults() const override { return applied_; }

  // Puts another component (a driver for the real one, a bridge to a remote process, a test
  // double) in place of the simulated one of the same name: commands go to it, it is advanced
  // each tick, faults apply to it; give it sink() as its event sink. base(), arm(), ... still
  // return the simulated ones. Throws CommandError for a name that is none of the description's.
  void replace(std::unique_ptr<Component> component);
  EventSink sink();

  SimWorld& world() { return world_; }
  const SimWorld& world() const { return world_; }
  // The simulation's truth as plain data, taken again whenever the world has changed.
  const RobotState& state() const override;
  const SimTimings& timings() const { return timings_; }
  const RobotDescription& description() const { return description_; }
  const RobotDescription* robot_description() const override { return &description_; }
  // The first simulated component of each kind; std::logic_error when the robot has none.
  SimBase& base() { return first<SimBase>("base"); }
  SimArm& arm() { return first<SimArm>("arm"); }
  SimGripper& gripper() { return first<SimGripper>("gripper"); }
  SimCamera& camera() { return first<SimCamera>("camera"); }
  SimDisplay& display() { return first<SimDisplay>("display"); }
  SimTray& tray() { return first<SimTray>("tray"); }
  SimDoorActuator& door_actuator() { return first<SimDoorActuator>("door"); }
  // The simulated component of that name (not its replacement); nullptr for none.
  Component* simulated(std::string_view name);

  // The bumper as last reported by the base's events (its bumper_pressed / bumper_released).
  bool bumper_pressed() const override { return bumper_pressed_; }

  const std::vector<LoggedCommand>& commands() const override { return commands_; }
  const std::vector<LoggedEvent>& events() const override { return events_; }

 private:
  void on_event(const Event& e);
  void apply(const Fault& f);
  void door_news(const std::string& role, const std::string& door);
  template <class T>
  T& first(const char* kind) {
    for (const auto& c : sims_)
      if (auto* t = dynamic_cast<T*>(c.get())) return *t;
    throw std::logic_error(std::string("the robot ") + description_.name + " has no simulated " + kind);
  }

  RobotDescription description_;
  SimTimings timings_;
  SimWorld world_;
  mutable std::optional<RobotState> state_;  // world_.state() at state_->revision
  std::vector<SimSpec> specs_;                     // one per component, in the description's order
  std::vector<std::unique_ptr<Component>> sims_;   // the simulated components, in that order
  std::vector<Component*> routes_;  // who gets each component's commands, in advance order
  std::set<std::string, std::less<>> bumper_on_, bumper_off_;  // the bases' bumper events
  std::vector<std::unique_ptr<Component>> replacements_;
  EventSink forward_;
  const exec::Executor* clock_ = nullptr;
  Duration now_{0};
  std::uint64_t next_request_ = 1;
  bool bumper_pressed_ = false;
  std::atomic<bool> emergency_pressed_{false};
  std::uint64_t seen_revision_ = 0;
  std::vector<Fault> pending_faults_;  // sorted by time
  std::vector<AppliedFault> applied_;
  std::vector<LoggedCommand> commands_;
  std::vector<LoggedEvent> events_;
};

// An observer of a run with the simulated robot: shows the executor's messages (DisplayMessage,
// DisplayAgentStatus) on the robot's display and records the states each agent went through.
class RunObserver : public exec::ExecutionObserver {
 public:
  struct StateVisit {
    std::string agent, state;
    Duration at{0};
  };
  // `failed_state`: the final state a failure leads to (the translator's PlanFailed).
  // `description`: which events are failures, where the messages are shown; by default the
  // robot's own (robot.robot_description()). Without one, an event with a `reason` is a failure
  // and nothing is shown. `run_start`: the robot's time at the executor's time 0 (a replan's
  // executor starts at 0 while the robot's clock goes on), so that states and events compare.
  explicit RunObserver(CommandPort& robot, std::string failed_state = "PlanFailed",
                       const RobotDescription* description = nullptr, Duration run_start = Duration{0})
      : robot_(robot),
        failed_state_(std::move(failed_state)),
        description_(description ? description : robot.robot_description()),
        run_start_(run_start) {}

  void state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) override;
  void agent_ended(const exec::AgentOutcome& outcome, Duration time) override;
  // The emergency event posted by the supervisor (a stop from the page, the API, Ctrl-C) is
  // not one of the robot's events: it is remembered here to explain the failure it caused.
  void event_delivered(const exec::Moment& at, std::string_view name, bool external, bool awaited) override;
  void message(const exec::Moment& at, std::string_view kind, std::string_view type, std::string_view text) override;
  // The display's lines said in the person's words (package::PersonText::say) before they are
  // shown; the agent status lines (type STATUS) are the engineer's and stay as they are.
  void say_with(std::function<std::string(std::string_view)> words) { words_ = std::move(words); }

  const std::vector<StateVisit>& visits() const { return visits_; }

  // Why an agent failed: the plan's state it was in, when, and the cause in words
  // (the failure event and its reason: "Base_Blocked: the door front-door is closed on the route
  // to w4; ...", "time-out in the state: no answer to tray.present(...) #6", the emergency event,
  // or the handler's error).
  struct Failure {
    std::string agent;
    std::string state;  // the state before the failed state (or the one it was in)
    Duration at{0};     // when it entered the failed state (or the run ended)
    std::string cause;
    bool refused = false;  // the entry check kept it out of `state` (its action's preconditions)
  };
  // One per agent that did not end well: ended in the failed state, failed, was stopped, was
  // refused a state, or was still running (give the run's result to see those).
  std::vector<Failure> failures() const;
  std::vector<Failure> failures(const exec::RunResult& result) const;
  // Why the run failed, in a few lines: the state the agent failed in and the cause (the failure
  // event and its reason, or a time-out with the commands left unanswered, or an agent error),
  // the faults that took effect, and where the robot is. Empty when every agent ended final in a
  // state other than PlanFailed.
  std::string failure_report() const;
  // The same for the agents of a run's result, which also lists those still running when the run
  // ended (tick limit, stop request).
  std::string failure_report(const exec::RunResult& result) const;

 private:
  std::vector<Failure> find_failures(const std::vector<exec::AgentOutcome>& agents) const;
  std::string report(const std::vector<Failure>& failures) const;
  bool is_failure(const Event& e) const;

  CommandPort& robot_;
  std::string failed_state_;
  const RobotDescription* description_;
  Duration run_start_{0};
  std::vector<Duration> emergencies_;  // when the emergency event was delivered (robot time)
  std::function<std::string(std::string_view)> words_;  // say_with's; empty: as written
  std::vector<StateVisit> visits_;
  std::vector<exec::AgentOutcome> ended_;
};

}  // namespace midas::robot
