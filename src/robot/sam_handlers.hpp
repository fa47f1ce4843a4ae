#pragma once
// The SAM robot's handlers (docs/handlers.md), bound to a robot's components (a
// SimRobot in process, or remote ones through a CommandPort): each
// command handler sends one command to a component and returns at once; the result comes back as
// the component's event. DisplayMessage and DisplayAgentStatus are the executor's built-ins; a
// RunObserver shows their text on the robot's display.
#include <string>
#include <vector>

#include "exec/registry.hpp"
#include "robot/sim_robot.hpp"

namespace midas::robot {

// Registers CommandBaseMoveTo, CommandBaseStop, Base_IsBumperPressed, CommandArmMoveCartesian,
// CommandArmMoveUntilBarrier, CommandArmStop, CommandGripperOpen, CommandGripperClose and
// CommandCameraRecognize. Word arguments are checked at load time against the robot's world
// (waypoints, poses, items, scenes) and the gripper's actions. `robot` must outlive the registry.
void register_sam_handlers(exec::HandlerRegistry& registry, CommandPort& robot);

// The names register_sam_handlers adds, sorted.
std::vector<std::string> sam_handler_names();

}  // namespace midas::robot
