#pragma once
// The simulated robot of this process as a mission's robot (robot_link.hpp): a SimRobot on the
// package's home, with the faults injected.
#include <memory>

#include "robot/robot_link.hpp"

namespace midas::robot {

std::shared_ptr<RobotProvider> simulated_robot();

}  // namespace midas::robot
