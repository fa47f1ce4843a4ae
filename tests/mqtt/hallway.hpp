#pragma once
// The MQTT tests' world: the seed's Table 2 problem (examples/sam/problem.pddl, the same names)
// in a hallway 8 m by 1.6 m with cells of 0.1 m and walls round it. pt1..pt5 lie 1.6 m apart on
// its axis; the table (at pt2) holds the migralgine; the person waits at pt5; the door `hall`
// crosses the hallway at x = 4.8, between pt3 and pt4. The migralgine lies 1.2 m ahead of pt2,
// out of the arm's reach: the base approaches it. Shared by the tests and the component
// processes they start, so that both sides load the same world.
#include <string>

#include "world/world_model.hpp"

namespace midas::mqtt::testing {

inline world::World hallway() {
  world::World w;
  w.file = "hallway.yaml";
  w.map.resolution_m = 0.1;
  w.map.width = 80;
  w.map.height = 16;
  for (int row = 0; row < w.map.height; ++row)
    for (int col = 0; col < w.map.width; ++col)
      w.map.occupied.push_back(row == 0 || col == 0 || row == w.map.height - 1 || col == w.map.width - 1);
  w.robot.start = "pt1";
  w.robot.radius_m = 0.25;
  w.robot.speed_m_s = 0.4;
  w.robot.arm_speed_m_s = 0.1;
  w.robot.arm.rest = {"ptr3", "rotr3", {0.20, 0.0, 0.40}, {}};
  w.robot.arm.transport = {"ptrt", "rotrt", {0.25, 0.0, 0.50}, {}};
  w.robot.arm.drop = {"ptrd", "rotrd", {0.55, 0.0, 0.30}, {}};
  w.robot.arm.hand_over = {"ptrh", "rotrh", {0.50, 0.10, 0.90}, {}};
  for (int i = 1; i <= 5; ++i)
    w.waypoints.push_back({"pt" + std::to_string(i), {{0.8 + 1.6 * (i - 1), 0.8}, 0.0}, "", {}});
  w.person = {"Alice", "pt5"};
  w.doors.push_back({"hall", {{{4.75, 0.0}, {4.85, 0.0}, {4.85, 1.6}, {4.75, 1.6}}}, true, {}, {}});
  w.scenes.push_back({"table", "pt2", {"ptr1", "rotr1", {0.60, 0.0, 0.80}, {}}, "", {}});
  world::Item pill;
  pill.name = "migralgine";
  pill.label = "migraine tablets";
  pill.scene = "table";
  pill.waypoint = "pt2";
  pill.approach = {"ptr2", "rotr2", {0.70, 0.05, 0.75}, {}};
  pill.at = world::Point3{1.2, 0.05, 0.75};
  w.items.push_back(pill);
  return w;
}

}  // namespace midas::mqtt::testing
