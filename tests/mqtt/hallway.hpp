#pragma once
// The MQTT tests' world: the seed's Table 2 problem (examples/sam/problem.pddl, the same names)
// in a hallway 8 m by 1.6 m with cells of 0.1 m and walls round it. pt1..pt5 lie 1.6 m apart on
// its axis; the table (at pt2) holds the migralgine; the person waits at pt5; the door `hall`
// crosses the hallway at x = 4.8, between pt3 and pt4. The migralgine lies 1.2 m ahead of pt2,
// out of the arm's reach: the base approaches it. Shared by the tests and the component
// processes they start, so that both sides load the same world.
#include "../support/table2_world.hpp"

namespace midas::mqtt::testing {

inline world::World hallway() {
  return ::midas::testing::table2_passage({.file = "hallway.yaml",
                                           .width_cells = 80,
                                           .height_cells = 16,
                                           .height_m = 1.6,
                                           .first_x_m = 0.8,
                                           .spacing_m = 1.6,
                                           .axis_y_m = 0.8,
                                           .door_west_m = 4.75,
                                           .door_east_m = 4.85,
                                           .radius_m = 0.25,
                                           .speed_m_s = 0.4,
                                           .arm_speed_m_s = 0.1,
                                           .pill_at = world::Point3{1.2, 0.05, 0.75}});
}

}  // namespace midas::mqtt::testing
