#pragma once
// What a generic simulated component is told by the robot description: its name, its kind (the
// `simulation` of robot.yaml), which of the kind's behaviours each of its commands is, which
// field carries what, and the events it answers with. The simulated components know behaviours
// and roles (docs/robot.md lists them per kind); every verb, field and event name comes from here.
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/diagnostic.hpp"
#include "robot/component.hpp"
#include "robot/description.hpp"

namespace midas::robot {

// One command as its simulated component sees it.
struct SimCommand {
  std::string verb;
  std::string behaviour;  // empty when chosen by the word of `word_field`
  std::vector<std::pair<std::string, std::string>> by_word;  // word -> behaviour
  std::string word_field;
  std::string success;   // the command's first answer that is no failure
  std::string failure;   // its failure answer
  std::string observed;  // the failure event's observed field (the door it met, the item not found)
  std::map<std::string, std::string, std::less<>> fields;  // role -> the command's field
};

class SimSpec {
 public:
  std::string name;
  std::string kind;
  std::vector<SimCommand> commands;
  std::map<std::string, std::string, std::less<>> events;  // role of an unasked event -> its name
  std::map<std::string, double, std::less<>> settings;

  // The command of that verb; CommandError naming the known verbs for another.
  const SimCommand& command(const Command& c) const;
  // Which behaviour the command is (by its verb, or by its word); CommandError for a word the
  // description does not give.
  const std::string& behaviour(const SimCommand& sc, const Command& c) const;
  // The command's field that carries `role` (the role's own name when the description says none).
  std::string field(const SimCommand& sc, std::string_view role) const;
  // The string argument that carries `role`; CommandError when missing or mistyped.
  const std::string& text(const Command& c, const SimCommand& sc, std::string_view role) const;
  std::int64_t integer(const Command& c, const SimCommand& sc, std::string_view role) const;
  // The command of this behaviour (nullptr for none), for events sent without a command.
  const SimCommand* of_behaviour(std::string_view behaviour) const;
  // The unasked event sent for `role` ("" when the description has none: it is not sent).
  std::string event(std::string_view role) const;
  double setting(std::string_view name, double fallback) const;
  // The success or failure event of `sc`, with the request id.
  Event success(const SimCommand& sc, Fields fields, std::uint64_t request) const;
  Event failure(const SimCommand& sc, std::string reason, std::uint64_t request, Fields fields = {}) const;
};

// The configuration of one component of the description (unchecked: see check_simulation).
SimSpec sim_spec(const ComponentSpec& component, const RobotDescription& description);

// What a simulation kind offers, for robot.yaml's writer and for the checks.
struct SimKind {
  std::string name;
  std::vector<std::string> behaviours;  // of its commands
  std::vector<std::string> answerless;  // behaviours that need no answer (stop, show)
  std::vector<std::string> events;      // roles of the events it sends unasked
  std::vector<std::string> settings;
};
const std::vector<SimKind>& simulation_kinds();
const SimKind* simulation_kind(std::string_view name);

// Every problem of the description's simulation keys, at their file:line:col: an unknown kind, a
// command that simulates a behaviour its kind lacks (or a word the command does not take), an
// answered behaviour with no success event, an event or setting the kind does not know.
std::vector<Diagnostic> check_simulation(const RobotDescription& description);

}  // namespace midas::robot
