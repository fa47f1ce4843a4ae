#pragma once
// examples/sam/robot.yaml, read once: the description the SAM tests build their simulated robot
// and their handlers from.
#include <string>

#include "common/files.hpp"
#include "robot/description.hpp"

namespace midas::testing {

inline const robot::RobotDescription& sam_robot() {
  static const robot::RobotDescription d = [] {
    std::string file = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/robot.yaml";
    return robot::read_robot_description(read_file(file), file);
  }();
  return d;
}

}  // namespace midas::testing
