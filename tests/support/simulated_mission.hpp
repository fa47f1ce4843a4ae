#pragma once
// Mission options for a test's run on the simulated robot of this process (the supervisor itself
// knows no robot: MissionOptions::robot says which it runs on).
#include "robot/sim_link.hpp"
#include "supervisor/mission.hpp"

namespace midas::testing {

inline supervisor::MissionOptions simulated(supervisor::MissionOptions o = {}) {
  if (!o.robot) o.robot = robot::simulated_robot();
  return o;
}

}  // namespace midas::testing
