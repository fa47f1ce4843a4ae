// The page's copy of the robot's state, taken on the mission's thread.
#include "robot/robot_state.hpp"
#include "server/live_mission.hpp"
#include "server/world_snapshot.hpp"

namespace midas::server {

WorldSnapshot snapshot_of(const robot::RobotState& state) {
  WorldSnapshot s;
  s.robot = state.pose;
  s.robot_waypoint = state.waypoint;
  s.distance_driven_m = state.distance_driven_m;
  s.gripper_open = state.gripper_open;
  s.held = state.held;
  for (const auto& [name, item] : state.items)
    s.items.push_back({name, std::string(robot::place_name(item.place)), item.scene, item.waypoint, item.at, item.missing});
  for (const auto& [door, open] : state.doors) s.doors.push_back({door, open});
  return s;
}

void LiveMission::world_changed(const robot::RobotState& state, supervisor::Duration time) {
  world_snapshot(snapshot_of(state), time);
}

}  // namespace midas::server
