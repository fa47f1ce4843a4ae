#pragma once
// Fault injection for the simulated robot: `--fault NAME[=ARG][@SECONDS]` (repeatable) or the
// world file's faults. docs/robot.md describes each fault's effect.
//
//   door-closed=DOOR      the door closes (a base on a route through it stops before it)
//   door-opened=DOOR      the door opens (the robot learns it from the door's sensor only)
//   door-stuck=DOOR       the door does not move: a door actuator or an arm fails to open it
//   arm-fails             the next arm command (move or barrier move, not the gripper) fails
//   object-missing=ITEM   the item is not where the world says (camera and barrier miss it)
//   object-moved=ITEM:SCENE  the item really lies in SCENE, not where the world file says
//   silent=COMPONENT      a component of the robot description accepts commands and never answers
//   bumper                the base's bumper is pressed
//   emergency-stop        the person presses the emergency stop (the description's emergency_event)
//
// @SECONDS is the simulated time at which the fault happens (default 0: from the start).
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "robot/component.hpp"
#include "robot/description.hpp"
#include "world/world_model.hpp"

namespace midas::robot {

struct Fault {
  enum class Kind { DoorClosed, DoorOpened, ArmFails, ObjectMissing, ObjectMoved, Silent, Bumper, EmergencyStop, DoorStuck };
  Kind kind = Kind::ArmFails;
  std::string arg;   // the door, item or component (object-moved: the item)
  std::string scene; // object-moved: where the item really lies
  Duration at{0};    // simulated time since the start
  std::string text;  // as given, for reports: "door-closed=kitchen@12"
};

std::string_view fault_name(Fault::Kind k);  // "door-closed", ...
// "door-closed=DOOR, door-opened=DOOR, arm-fails, object-missing=ITEM, object-moved=ITEM:SCENE, silent=COMPONENT, ..."
std::string fault_usage();

// Parses one fault's syntax. Throws InputError at `where` (e.g. {"--fault", 0, 0}) naming the text
// and what is wrong: unknown fault (listing the known ones), missing or unexpected argument, bad time.
Fault parse_fault(std::string_view text, const SourceLocation& where);

// Checks that the fault's argument names a door or item of this world, or a component of the
// robot description (silent=COMPONENT; not checked without a description), and that the robot
// has what the fault acts on (an arm for arm-fails, a base for bumper); throws InputError at
// `where` listing the known ones otherwise.
void check_fault(const Fault& fault, const world::World& world, const SourceLocation& where,
                 const RobotDescription* robot = nullptr);

// Parses and checks every text; one InputError with every problem.
std::vector<Fault> parse_faults(const std::vector<std::string>& texts, const world::World& world,
                                const SourceLocation& where, const RobotDescription* robot = nullptr);
// The same for the world file's faults (world.faults), each at its own line and column.
std::vector<Fault> parse_faults(const std::vector<world::FaultText>& listed, const world::World& world,
                                const RobotDescription* robot = nullptr);
// A run's faults: the world file's, then the command line's (`--fault`, reported as such).
std::vector<Fault> run_faults(const world::World& world, const std::vector<std::string>& command_line,
                              const RobotDescription* robot = nullptr);

}  // namespace midas::robot
