#pragma once
// The simulated robot's ground truth: where the robot, its arm, the items and the doors really
// are. It stands for physics: the simulated components read and change it, nothing else does.
// The supervisor reads the robot's state from it as plain data (state(): a RobotState, what a
// real robot would report), never the domain's facts: the binding writes those from the home graph.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "robot/robot_state.hpp"
#include "world/world_model.hpp"

namespace midas::robot {

// An arm pose of the world: one of the arm's named poses, or the approach pose of a scene or item.
struct KnownArmPose {
  enum class Kind { Named, SceneApproach, ItemApproach };
  Kind kind = Kind::Named;
  std::string owner;  // the named pose's name; the scene or item of an approach pose
  world::ArmPose pose;
};

class SimWorld {
 public:
  // The world as the world file describes it: the robot at its start waypoint with the arm at rest
  // and the gripper closed, items where they lie, doors as given. `world` must outlive this.
  explicit SimWorld(const world::World& world);

  const world::World& world() const { return *world_; }

  // --- Lookups in the world model (nullptr when there is none).
  const world::Waypoint* waypoint(std::string_view name) const;
  const world::Scene* scene(std::string_view name) const;
  const world::Door* door(std::string_view name) const;
  // Every known pose with this position and rotation symbol (a pose may serve twice, e.g. as the
  // approach of a scene and of an item).
  std::vector<const KnownArmPose*> arm_poses(std::string_view position, std::string_view rotation) const;
  const std::vector<KnownArmPose>& arm_poses() const { return poses_; }

  // --- The robot's base.
  world::Pose2 robot_pose;
  std::string robot_waypoint;  // the waypoint it stands at; empty while between waypoints
  double distance_driven_m = 0;
  // The waypoint it stands at or, between waypoints, the nearest one (for the PDDL state).
  std::string nearest_waypoint() const;

  // --- The arm and gripper.
  std::string arm_position;  // the point3D symbol of the arm's pose; empty between poses
  std::string arm_rotation;  // its rotation3D symbol
  world::Point3 arm_xyz;     // the gripper base in the robot frame (between poses too)
  bool gripper_open = false;
  std::string held;          // the item in the gripper; empty when none
  std::string between_jaws;  // the item the optical barrier sees; empty when none
  bool arm_at(const world::ArmPose& p) const { return arm_position == p.position && arm_rotation == p.rotation; }
  // Where the gripper is on the floor plane, in the map frame.
  world::Point2 gripper_point() const { return world::map_point(robot_pose, arm_xyz); }
  // How far the item lies from the base's centre; nullopt when it lies nowhere (held, with the
  // person, unknown).
  std::optional<double> item_distance(std::string_view item) const;
  // Why the arm cannot reach the item from where the base stands ("the book is out of the arm's
  // reach: it lies 0.95 m from the base, the arm reaches 0.80 m"); nullopt when it can.
  std::optional<std::string> beyond_reach(std::string_view item) const;

  // --- Items.
  const ItemState* item(std::string_view name) const;
  ItemState* item(std::string_view name);
  const std::map<std::string, ItemState, std::less<>>& items() const { return items_; }
  // "at w5", "in the shelf (at w2)", "in the gripper", "with the person"; "(missing)" appended.
  std::string where(std::string_view item) const;
  // Puts an item down: in a scene, at a waypoint (`at` where it lands; by default where its
  // approach pose reaches from the waypoint), with the person; held by the gripper.
  void put_in_scene(std::string_view item, std::string_view scene, std::optional<world::Point2> at = std::nullopt);
  void put_at_waypoint(std::string_view item, std::string_view waypoint, std::optional<world::Point2> at = std::nullopt);
  void give_to_person(std::string_view item);
  void grip(std::string_view item);

  // --- Doors. Every change bumps doors_version(), so that a moving base re-checks its route.
  bool door_open(std::string_view door) const;
  void set_door(std::string_view door, bool open);
  std::set<std::string> closed_doors() const;
  std::uint64_t doors_version() const { return doors_version_; }
  // Fault door-stuck: the door does not move, whoever tries to open or close it.
  std::set<std::string, std::less<>> stuck_doors;
  bool door_stuck(std::string_view door) const { return stuck_doors.count(door) > 0; }
  // What the robot's map says, not the ground truth: the doors it believes closed (the world
  // file's, plus those its base found closed, minus those its arm opened). The base routes with
  // these, so that it learns of a door closed since only by driving up to it.
  std::set<std::string> doors_believed_closed;

  // --- As plain data: what a real robot would report of itself (RobotState), and back (a
  // simulated component in another process takes the others' changes; doors and items it does
  // not know are left alone).
  RobotState state() const;
  void assign(const RobotState& s);

  // --- Changes. Whoever changes a field above calls touch() (the methods here do it themselves),
  // so that a viewer redraws only when something moved.
  void touch() { ++revision_; }
  std::uint64_t revision() const { return revision_; }

 private:
  const world::World* world_;
  std::vector<KnownArmPose> poses_;
  std::map<std::string, ItemState, std::less<>> items_;
  std::map<std::string, bool, std::less<>> doors_;
  std::uint64_t doors_version_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace midas::robot
