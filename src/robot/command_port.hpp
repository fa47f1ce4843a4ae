#pragma once
// What the command handlers and a run's observer need of a robot, wherever its components run: in
// this process (SimRobot) or in other processes behind an MQTT broker (mqtt::RemoteRobot). The
// handlers send commands through it; the observer reads the logs and the state for its reports.
#include <cstdint>
#include <string>
#include <vector>

#include "robot/component.hpp"
#include "robot/description.hpp"
#include "robot/faults.hpp"
#include "robot/robot_state.hpp"

namespace midas::robot {

struct LoggedCommand {
  Duration at{0};
  Command command;
};
struct LoggedEvent {
  Duration at{0};
  Event event;
};
struct AppliedFault {
  Duration at{0};  // when it took effect
  Fault fault;
};

class CommandPort {
 public:
  virtual ~CommandPort() = default;

  // Sends a command to its component; returns its request id (1, 2, ...). Throws CommandError for
  // an unknown component or a malformed command. Never waits for the action to end: its result
  // comes back as an event.
  virtual std::uint64_t send(Command c) = 0;
  std::uint64_t send(std::string component, std::string verb, Fields args = {}) {
    return send(Command{std::move(component), std::move(verb), std::move(args), 0});
  }

  // Every event from now on also goes to `sink` (the executor's queue, the supervisor).
  virtual void connect(EventSink sink) = 0;
  // One tick of the run's clock, after the executor's step, with its time: the components move,
  // and their events go out. True when the world changed in this tick (for a viewer: redraw).
  virtual bool advance(Duration now) = 0;

  // The bumper as last reported by the base's events (its bumper_pressed / bumper_released).
  virtual bool bumper_pressed() const = 0;
  // The robot and the home as this side knows them, as plain data: the simulation's truth in
  // process, the components' last reports for remote ones.
  virtual const RobotState& state() const = 0;
  // The run's time: of the last advance, or the executor's.
  virtual Duration now() const = 0;

  virtual const std::vector<LoggedCommand>& commands() const = 0;
  virtual const std::vector<LoggedEvent>& events() const = 0;
  virtual const std::vector<AppliedFault>& applied_faults() const = 0;
  // The robot description its components follow, when this side has one (nullptr otherwise).
  virtual const RobotDescription* robot_description() const { return nullptr; }
  // The commands no event has answered yet (in the order sent). With a description, commands
  // that have no answers (stops, the display's) are left out.
  std::vector<LoggedCommand> unanswered(const RobotDescription* description = nullptr) const;
};

}  // namespace midas::robot
