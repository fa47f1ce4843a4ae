#pragma once
// The robot's components behind an MQTT broker as a mission's robot (robot/robot_link.hpp; issue 8,
// docs/mqtt.md): the `midas component` processes, reached through a RemoteRobot.
#include <memory>

#include "mqtt/remote_robot.hpp"
#include "robot/robot_link.hpp"

namespace midas::mqtt {

// Each open() connects to the broker and waits until every component is online; it throws
// std::runtime_error naming the broker or the components missing.
std::shared_ptr<robot::RobotProvider> robot_behind_broker(RemoteOptions options);

}  // namespace midas::mqtt
