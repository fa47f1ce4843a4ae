#pragma once
// What the robot tells of itself and of the home around it, as plain data: where the base is,
// the arm's pose, what the gripper (or tray) holds, the items and doors as its sensors last
// reported them. The supervisor, the page and the MQTT protocol read this and nothing else of
// the robot; the simulation (SimWorld) is one way to produce it, the components' reports over
// MQTT another.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "world/world_model.hpp"

namespace midas::robot {

// Where an item is.
enum class ItemPlace {
  Scene,     // lies in a scene (and so at the scene's waypoint)
  Waypoint,  // lies at a waypoint, in no scene (let go of there, facing no scene)
  Held,      // in the gripper
  Person,    // the person took it from the gripper
};
std::string_view place_name(ItemPlace p);  // "scene", "waypoint", "held", "person"

struct ItemState {
  std::string name;
  ItemPlace place = ItemPlace::Waypoint;
  std::string scene;     // ItemPlace::Scene
  std::string waypoint;  // Scene (the scene's) and Waypoint; empty otherwise
  // Where it lies on the floor plane, in the map frame (Scene and Waypoint): how far the arm must
  // reach for it. Nullopt when held or with the person.
  std::optional<world::Point2> at;
  // Fault object-missing: the item is not where everyone believes (scene and waypoint above):
  // the camera does not see it and the optical barrier does not cross it.
  bool missing = false;
};

struct RobotState {
  // The base.
  world::Pose2 pose;
  std::string waypoint;          // the waypoint it stands at; empty while between waypoints
  std::string nearest_waypoint;  // that one, or between waypoints the nearest
  double distance_driven_m = 0;
  // The arm: the symbols of its named pose, empty between poses (and for a robot without one).
  std::string arm_position, arm_rotation;
  world::Point3 arm_xyz;     // the gripper base in the robot frame (between poses too)
  std::string between_jaws;  // the item the gripper's optical barrier sees; empty when none
  bool gripper_open = false;
  std::string held;  // the item the gripper or tray carries; empty when none
  // The home as the robot's sensors report it.
  std::map<std::string, ItemState, std::less<>> items;
  std::map<std::string, bool, std::less<>> doors;  // door -> open
  // Bumped by every change, so that a viewer redraws only when something moved.
  std::uint64_t revision = 0;

  const ItemState* item(std::string_view name) const;
  bool door_open(std::string_view door) const;  // an unknown door is open
};

// The robot and the home as the world file puts them at the start: the base at its start
// waypoint, the arm at rest with the gripper closed (holding what the file says), the items where
// they lie, the doors as given. What a robot reached over the network is believed to be until
// its components report, and what the simulation starts from.
RobotState initial_state(const world::World& world);

}  // namespace midas::robot
