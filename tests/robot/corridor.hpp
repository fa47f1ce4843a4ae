#pragma once
// The robot tests' world: the seed's Table 2 problem (examples/sam/problem.pddl) laid out in a
// corridor 10 m long and 2 m wide, cells of 0.1 m, walls all round. Waypoints pt1..pt5 stand 2 m
// apart on its axis (y = 1); the table (scene, at pt2) holds the migralgine; the person waits at
// pt5; the door `hall` spans the corridor at x = 6 (between pt3 and pt4). The names are those of
// problem.pddl, so that its plan runs here.
#include <chrono>
#include <string>
#include <vector>

#include "robot/sim_robot.hpp"
#include "world/route.hpp"
#include "world/world_model.hpp"
#include "../support/sam_robot.hpp"
#include "../support/table2_world.hpp"

namespace midas::robot::testing {

inline world::World corridor() {
  return ::midas::testing::table2_passage({.file = "corridor.yaml",
                                           .width_cells = 100,
                                           .height_cells = 20,
                                           .height_m = 2.0,
                                           .first_x_m = 1.0,
                                           .spacing_m = 2.0,
                                           .axis_y_m = 1.0,
                                           .door_west_m = 5.9,
                                           .door_east_m = 6.1,
                                           .radius_m = 0.3,
                                           .speed_m_s = 0.2,
                                           .arm_speed_m_s = 0.05,
                                           .pill_at = std::nullopt});
}

inline Duration ms(long long n) { return std::chrono::milliseconds(n); }
inline Duration seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}
inline double to_seconds(Duration d) { return std::chrono::duration<double>(d).count(); }

// A SimRobot on its own, on a 10 ms simulated clock, recording the events it sends.
struct Bench {
  explicit Bench(world::World w = corridor())
      : world(std::move(w)), planner(world), robot(::midas::testing::sam_robot(), world, planner) {
    robot.connect([this](const Event& e) { received.push_back({now, e}); });
    robot.advance(now);
  }
  // Advances tick by tick until an event named `name` arrives (true) or `limit` passes (false).
  bool run_until(const std::string& name, Duration limit = std::chrono::seconds(600)) {
    std::size_t seen = received.size();
    Duration end = now + limit;
    while (now < end) {
      tick();
      for (std::size_t i = seen; i < received.size(); ++i)
        if (received[i].event.name == name) return true;
      seen = received.size();
    }
    return false;
  }
  void run_for(Duration d) {
    Duration end = now + d;
    while (now < end) tick();
  }
  void tick() {
    now += ms(10);
    robot.advance(now);
  }
  const Event& last() const { return received.back().event; }
  Duration last_at() const { return received.back().at; }
  std::string reason() const {
    auto it = last().fields.find("reason");
    return it == last().fields.end() ? std::string() : std::get<std::string>(it->second);
  }

  world::World world;
  world::RoutePlanner planner;
  SimRobot robot;
  Duration now{0};
  std::vector<LoggedEvent> received;
};

}  // namespace midas::robot::testing
