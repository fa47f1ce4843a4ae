#pragma once
// examples/sam/robot.yaml, read once: the description the SAM tests build their simulated robot
// and their handlers from.
#include <string>

#include "common/files.hpp"
#include "robot/description.hpp"

namespace midas::testing {

inline const robot::RobotDescription& sam_robot() {
  static const robot::RobotDescription d = [] {
#ifdef MIDAS_SOURCE_DIR
    std::string file = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/robot.yaml";
#else  // a fuzz target: from this header's place in the tree
    std::string here = __FILE__;
    std::string file = here.substr(0, here.rfind('/')) + "/../../examples/sam/robot.yaml";
#endif
    return robot::read_robot_description(read_file(file), file);
  }();
  return d;
}

}  // namespace midas::testing
