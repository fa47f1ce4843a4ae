// The snapshot of the simulated robot's world, taken on the mission's thread.
#include "robot/sim_world.hpp"
#include "server/live_mission.hpp"
#include "server/world_snapshot.hpp"

namespace midas::server {

WorldSnapshot snapshot_of(const robot::SimWorld& world) {
  WorldSnapshot s;
  s.robot = world.robot_pose;
  s.robot_waypoint = world.robot_waypoint;
  s.distance_driven_m = world.distance_driven_m;
  s.gripper_open = world.gripper_open;
  s.held = world.held;
  for (const auto& [name, item] : world.items()) {
    s.items.push_back({name, std::string(robot::place_name(item.place)), item.scene, item.waypoint, item.at, item.missing});
  }
  for (const auto& door : world.world().doors) s.doors.push_back({door.name, world.door_open(door.name)});
  return s;
}

void LiveMission::world_changed(const robot::SimWorld& world, supervisor::Duration time) {
  world_snapshot(snapshot_of(world), time);
}

}  // namespace midas::server
