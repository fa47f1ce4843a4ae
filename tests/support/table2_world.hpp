#pragma once
// The seed's Table 2 problem (examples/sam/problem.pddl, the same names, so that its plan runs)
// laid out in a straight passage of 0.1 m cells with walls all round: pt1..pt5 evenly spaced on
// its axis, the table (scene, at pt2) holding the migralgine, the person at pt5, the door `hall`
// across the passage between pt3 and pt4. The robot tests' corridor and the MQTT tests' hallway
// are two sizes of it.
#include <optional>
#include <string>

#include "world/world_model.hpp"

namespace midas::testing {

struct PassageLayout {
  std::string file;                 // the world's name in messages
  int width_cells = 0, height_cells = 0;
  double height_m = 0;                                // height_cells * 0.1, as the door spans it
  double first_x_m = 0, spacing_m = 0, axis_y_m = 0;  // pt1's x, between waypoints, the axis
  double door_west_m = 0, door_east_m = 0;            // the door's polygon spans the passage
  double radius_m = 0, speed_m_s = 0, arm_speed_m_s = 0;
  std::optional<world::Point3> pill_at;  // where the migralgine really lies (robot frame at pt2)
};

inline world::World table2_passage(const PassageLayout& l) {
  world::World w;
  w.file = l.file;
  w.map.resolution_m = 0.1;
  w.map.width = l.width_cells;
  w.map.height = l.height_cells;
  for (int row = 0; row < w.map.height; ++row)
    for (int col = 0; col < w.map.width; ++col)
      w.map.occupied.push_back(row == 0 || col == 0 || row == w.map.height - 1 || col == w.map.width - 1);
  w.robot.start = "pt1";
  w.robot.heading = "abm";  // the seed's single angle object
  w.robot.radius_m = l.radius_m;
  w.robot.speed_m_s = l.speed_m_s;
  w.robot.arm_speed_m_s = l.arm_speed_m_s;
  w.robot.arm.poses.push_back({"rest", {"ptr3", "rotr3", {0.20, 0.0, 0.40}, {}}, {}});
  w.robot.arm.poses.push_back({"transport", {"ptrt", "rotrt", {0.25, 0.0, 0.50}, {}}, {}});
  w.robot.arm.poses.push_back({"drop", {"ptrd", "rotrd", {0.55, 0.0, 0.30}, {}}, {}});
  w.robot.arm.poses.push_back({"hand_over", {"ptrh", "rotrh", {0.50, 0.10, 0.90}, {}}, {}});
  w.robot.arm.start = "rest";
  w.robot.arm.person_takes = "hand_over";
  for (int i = 1; i <= 5; ++i)
    w.waypoints.push_back({"pt" + std::to_string(i), {{l.first_x_m + l.spacing_m * (i - 1), l.axis_y_m}, 0.0}, "", {}});
  w.person = {"Alice", "pt5"};
  w.doors.push_back(
      {"hall", {{{l.door_west_m, 0.0}, {l.door_east_m, 0.0}, {l.door_east_m, l.height_m}, {l.door_west_m, l.height_m}}},
       true, {}, {}});
  w.scenes.push_back({"table", "pt2", {"ptr1", "rotr1", {0.60, 0.0, 0.80}, {}}, "", {}});
  world::Item pill;
  pill.name = "migralgine";
  pill.label = "migraine tablets";
  pill.scene = "table";
  pill.waypoint = "pt2";
  pill.approach = {"ptr2", "rotr2", {0.70, 0.05, 0.75}, {}};
  pill.at = l.pill_at;
  w.items.push_back(pill);
  return w;
}

}  // namespace midas::testing
