#pragma once
// The moving parts of the world as the page draws them: the robot, the items, the doors. A plain
// copy taken on the mission's thread, so that HTTP threads never touch the simulation.
#include <optional>
#include <string>
#include <vector>

#include "world/world_model.hpp"

namespace midas::robot {
struct RobotState;
}

namespace midas::server {

struct ItemSnapshot {
  std::string name;
  std::string place;  // "scene", "waypoint", "held", "person"
  std::string scene;
  std::string waypoint;
  std::optional<world::Point2> at;  // where it lies on the floor plan (scene or waypoint)
  bool missing = false;
};

struct DoorSnapshot {
  std::string name;
  bool open = true;
};

struct WorldSnapshot {
  world::Pose2 robot;
  std::string robot_waypoint;  // empty between waypoints
  double distance_driven_m = 0;
  bool gripper_open = false;
  std::string held;
  std::vector<ItemSnapshot> items;
  std::vector<DoorSnapshot> doors;
};

WorldSnapshot snapshot_of(const robot::RobotState& state);

}  // namespace midas::server
