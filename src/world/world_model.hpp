#pragma once
// What the robot knows of its home: the metric map, named places, doors, scenes, objects, the
// person, and the robot itself. Loaded from a world file (YAML) that names a ROS map_server map
// (PGM occupancy grid + YAML); see docs/world.md. Plain data: the loader fills it, the init-state
// extraction, the route planner and the simulated robot read it.
//
// Coordinates are metres in the map frame (x right, y up, as map_server's origin); angles are
// radians, counter-clockwise from +x.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::world {

struct Point2 {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point2&, const Point2&) = default;
};

struct Pose2 {
  Point2 at;
  double theta = 0;
};

struct Point3 {
  double x = 0;
  double y = 0;
  double z = 0;
};

// A closed polygon (the last vertex joins the first).
struct Polygon {
  std::vector<Point2> vertices;
};

// A place the base can be sent to: a PDDL point2D object.
struct Waypoint {
  std::string name;  // w1 ... as in the seed
  Pose2 pose;
  std::string room;  // the room it lies in (empty if none)
  SourceLocation where;
};

struct Room {
  std::string name;
  Polygon area;
  SourceLocation where;
};

// A door is a polygon over the doorway: when closed its cells are blocked for the base.
struct Door {
  std::string name;
  Polygon area;
  bool open = true;
  std::vector<std::string> rooms;  // the rooms it joins (for messages: "the kitchen door")
  SourceLocation where;
  // For the robot's door opening: how long pushing it open takes (the action's cost), whether the arm
  // can open it at all, and how far from the polygon's centre the base may stand to reach its handle.
  double opening_time_s = 15;
  bool openable = true;
  double handle_reach_m = 1.0;
  // A contact sensor of the home reports the door's state: the robot learns that it closed when
  // it closes, not when the base meets it (the simulated robot's door-sensor event).
  bool sensor = false;
  Point2 centre() const;  // the mean of the polygon's vertices
};

struct ForbiddenZone {
  std::string name;
  Polygon area;
  SourceLocation where;
};

// A pose of the gripper's base, relative to the robot: a PDDL point3D and rotation3D pair. The
// position and rotation have their own names because the domain passes them as two symbols.
struct ArmPose {
  std::string position;  // point3D object, e.g. arm-high
  std::string rotation;  // rotation3D object, e.g. level
  Point3 xyz;            // metres, in the robot's frame
  Point3 rpy;            // roll, pitch, yaw in radians
};

// One of the arm's named poses (world.yaml's robot.arm.poses): "rest", "pour", "wave"... The
// domain's facts name its position and rotation; the name is the world file's and the graph's.
struct NamedArmPose {
  std::string name;
  ArmPose pose;
  SourceLocation where;
};

// The arm's named poses (those of the domain's arm pose facts other than approach poses), what the
// simulator does at some of them (their roles, by pose name), and how far it reaches.
struct ArmPoses {
  std::vector<NamedArmPose> poses;  // in the world file's order
  std::string start;         // role `start`: where the arm is when the robot starts (required with poses)
  std::string person_takes;  // role `person_takes`: released here at the person's waypoint, the item
                             // is the person's (none: a released item lands where the gripper is)
  // The farthest an item may lie from the base's centre, on the floor plane, for the gripper to
  // grasp it (the MANUS reaches about 0.8 m). Only the base can change that distance; the height
  // is the approach pose's business.
  double reach_m = 0.8;
  // The named pose, or nullptr when there is none of that name (an empty name: none).
  const ArmPose* pose(std::string_view name) const {
    for (const NamedArmPose& p : poses)
      if (p.name == name && !name.empty()) return &p.pose;
    return nullptr;
  }
  const ArmPose* start_pose() const { return pose(start); }
};

// A place things lie on (table, shelf, counter): the arm faces it from its waypoint.
struct Scene {
  std::string name;
  std::string waypoint;  // the base stands here to work at the scene
  ArmPose approach;      // the arm's pose for looking at the scene
  std::string room;
  SourceLocation where;
};

// Something the robot can grasp.
struct Item {
  std::string name;
  std::string label;     // what the person reads ("migraine tablets"); defaults to the name
  std::string icon;      // a short pictogram for the web page (an emoji), may be empty
  std::string scene;     // where it lies now; empty when it lies at `waypoint` with no scene
  std::string waypoint;  // the waypoint it can be grasped from (the scene's, when in a scene);
                         // both empty when the robot holds it (Robot::holding)
  ArmPose approach;      // the arm's pose for grasping it from there
  SourceLocation where;
  // Where it really lies, in the frame of the base standing at its waypoint (x ahead, y left,
  // z up: the frame of approach.xyz). Not given: where the approach pose says, within reach.
  std::optional<Point3> at;
};

struct Person {
  std::string name;      // for messages
  std::string waypoint;  // where the robot stands to serve the person (w5 in the seed)
};

struct Robot {
  std::string start;              // its start waypoint
  std::string heading;            // the object naming its heading, for a domain that has one (world.yaml)
  double radius_m = 0.35;         // obstacles are inflated by this much for the base
  double speed_m_s = 0.2;         // the seed's speed
  double arm_speed_m_s = 0.05;    // gripper speed for arm moves
  ArmPoses arm;
  std::string holding;            // the item in its clamp at the start; empty when the clamp is empty
};

// The map_server map: an occupancy grid (row 0 is the top of the image, as in the PGM).
struct OccupancyGrid {
  std::string image;           // path of the PGM, as resolved from the map YAML
  double resolution_m = 0.05;  // metres per cell
  Pose2 origin;                // map frame pose of the lower-left cell
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> occupied;  // width*height, 1 = occupied or unknown, row-major from the top
  bool is_occupied(int col, int row) const { return occupied[static_cast<std::size_t>(row) * width + col] != 0; }
};

// A fault of the world file (`faults:`), as written: robot::parse_faults reads it (the world
// stage comes before the robot's, which knows the faults' syntax).
struct FaultText {
  std::string text;  // "door-closed=front-door@12"
  SourceLocation where;
};

struct World {
  std::string file;      // the world file it was loaded from
  std::string map_file;  // the map_server YAML it names, as resolved (relative to the world file)
  OccupancyGrid map;
  // A route between two waypoints that passes this close to a third goes through the third: the
  // pair gets no route of its own (connectivity.hpp).
  double via_radius_m = 0.4;
  Robot robot;
  Person person;
  std::vector<Waypoint> waypoints;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<ForbiddenZone> forbidden;
  std::vector<Scene> scenes;
  std::vector<Item> items;
  std::vector<FaultText> faults;

  const Waypoint* waypoint(std::string_view name) const;
  const Door* door(std::string_view name) const;
  const Scene* scene(std::string_view name) const;
  const Item* item(std::string_view name) const;
  const Room* room(std::string_view name) const;
};

// A point of the robot's frame (x ahead, y left) seen from `base`, in the map frame.
Point2 map_point(const Pose2& base, const Point3& in_robot_frame);
// Where the item lies on the floor plane, in the map frame, as the world file says: its `at`, or
// the xyz of its approach pose, from its waypoint. Nullopt when it has no waypoint (held).
std::optional<Point2> item_point(const World& world, const Item& item);

}  // namespace midas::world
