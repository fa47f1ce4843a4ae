#pragma once
// A robot description (robot.yaml in a robot package, docs/robot-package.md): the robot's
// components, the commands each accepts with typed arguments and the handler that sends each, the
// events each sends and what those events tell the supervisor. Plain data: the handlers are
// registered from it (command_handlers.hpp), `midas robot check` checks a package against it, the
// supervisor reads failures and observations off it. Nothing in C++ knows a robot's components,
// commands or events but through this.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::robot {

// The type of a command argument.
struct ArgType {
  enum class Kind {
    Object,   // an object of a PDDL type of the domain (and its subtypes): `point2D`, `item`
    Word,     // a bare word; `one_of` lists the words allowed, empty: any
    Integer,
    Boolean,
    Text,     // a string (a message to show)
  };
  Kind kind = Kind::Word;
  std::string pddl_type;               // Object
  std::vector<std::string> one_of;     // Word
  std::string text() const;            // "point2D", "one of A, B", "integer", ...
};

// An argument: the handler's parameter (Target) and the command's field (target).
struct CommandArg {
  std::string param;  // as scenarios call the handler: GoTo(Target=w2)
  std::string field;  // as the component reads the command: base.move_to(target=w2)
  // What the field carries for the simulated component (docs/robot.md: each kind's roles, e.g.
  // `target`, `object`); default: the field's name.
  std::string carries;
  ArgType type;
  SourceLocation where;
};

struct CommandSpec {
  std::string verb;     // move_to
  std::string handler;  // GoTo: the scenario's call that sends it
  std::string summary;  // what it does, for `midas robot check` and the handler list
  std::vector<CommandArg> args;
  std::vector<std::string> answers;  // the events that answer it (one of them, once)
  bool stop = false;                 // stops the component at once; needs no answer
  // The base drives to the waypoint in this field: stopped on the way, the robot plans from a
  // point between its last waypoint and this one. Empty for other commands.
  std::string drives_to;
  // Which of its simulated component's behaviours the command is (docs/robot.md); default: the
  // verb. Or chosen by the word of its one word argument: {WORD: behaviour, ...}.
  std::string simulates;
  std::vector<std::pair<std::string, std::string>> simulates_by_word;
  SourceLocation where;
};

// What an event tells the supervisor about the home, beyond ending a state.
struct Observation {
  enum class Kind {
    None,
    DoorClosed,    // the door in `field` is closed (a drive met it, its sensor says so)
    DoorOpen,      // the door in `field` is open (its sensor says so)
    DoorStuck,     // the door in `field` is closed and does not open (its motor ran, the arm pulled)
    ItemNotFound,  // the item in `field` is not where it was believed
    Retry,         // the action failed, but a plan from the robot's actual state may do it
  };
  Kind kind = Kind::None;
  std::string field;  // the event's field that names the door or item
};

struct EventSpec {
  std::string name;     // Base_Blocked
  std::string summary;  // when it is sent
  bool failure = false;  // the action failed; the report quotes its `reason` field
  Observation observes;
  // For an event that answers no command: what the simulated component sends it for
  // (`bumper_pressed`, `taken`, docs/robot.md).
  std::string simulates;
  SourceLocation where;
};

// A condition handler (a BOOLEAN the scenario's triggers test) that is true from one event of
// the component until another: Base_IsBumperHit between Base_BumperHit and
// Base_BumperFree.
struct LatchSpec {
  std::string handler;
  std::string set_by;    // event that makes it true
  std::string reset_by;  // event that makes it false
  std::string summary;
  SourceLocation where;
};

struct ComponentSpec {
  std::string name;        // base: the component commands are sent to
  std::string simulation;  // the generic simulated component that stands in for it (docs/robot.md)
  std::vector<CommandSpec> commands;
  std::vector<EventSpec> events;
  std::vector<LatchSpec> latches;
  // Figures for the simulated component (`ready_after_s` of an appliance, docs/robot.md).
  std::vector<std::pair<std::string, double>> settings;
  SourceLocation where;

  const CommandSpec* command(std::string_view verb) const;
};

struct RobotDescription {
  std::string name;
  std::string file;
  std::vector<ComponentSpec> components;
  // The event the person's emergency stop sends (the supervisor posts it when asked to stop;
  // the handler library's AllStates block catches it).
  std::string emergency_event;
  std::string display;  // the component that shows the executor's messages to the person (verb show)
  // Sent before a replan when the arm stopped between named poses (an action stopped halfway),
  // so that the planner starts from a pose it knows; the run waits for its answer. Empty: none.
  struct FixedCommand {
    std::string component, verb;
    std::vector<std::pair<std::string, std::string>> fields;
    SourceLocation where;
  };
  FixedCommand return_to_pose;

  // The command that stops the drive in progress (the stop of the component with a drives_to
  // command); nullptr for a robot that does not drive.
  const ComponentSpec* drive_component() const;

  const ComponentSpec* component(std::string_view name) const;
  // The command a handler sends, and its component; nullptr for none.
  const CommandSpec* command_of_handler(std::string_view handler, const ComponentSpec** component = nullptr) const;
  const LatchSpec* latch(std::string_view handler) const;
  // The event of that name, from any component (nullptr for none).
  const EventSpec* event(std::string_view name) const;
  // Every handler the description registers (commands and latches), sorted.
  std::vector<std::string> handler_names() const;
};

// Reads and checks robot.yaml. Throws InputError with every problem found at file:line:col:
// YAML syntax, unknown keys, a handler named twice, an answer no component sends, a type that
// is none of the kinds, an observation of an unknown kind or a missing field.
RobotDescription read_robot_description(std::string_view text, const std::string& file);

}  // namespace midas::robot
