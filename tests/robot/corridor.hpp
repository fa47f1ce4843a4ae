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

namespace midas::robot::testing {

inline world::World corridor() {
  world::World w;
  w.file = "corridor.yaml";
  w.map.resolution_m = 0.1;
  w.map.width = 100;
  w.map.height = 20;
  for (int row = 0; row < w.map.height; ++row)
    for (int col = 0; col < w.map.width; ++col)
      w.map.occupied.push_back(row == 0 || col == 0 || row == w.map.height - 1 || col == w.map.width - 1);
  w.robot.start = "pt1";
  w.robot.radius_m = 0.3;
  w.robot.speed_m_s = 0.2;
  w.robot.arm_speed_m_s = 0.05;
  w.robot.arm.rest = {"ptr3", "rotr3", {0.20, 0.0, 0.40}, {}};
  w.robot.arm.transport = {"ptrt", "rotrt", {0.25, 0.0, 0.50}, {}};
  w.robot.arm.drop = {"ptrd", "rotrd", {0.55, 0.0, 0.30}, {}};
  w.robot.arm.hand_over = {"ptrh", "rotrh", {0.50, 0.10, 0.90}, {}};
  for (int i = 1; i <= 5; ++i)
    w.waypoints.push_back({"pt" + std::to_string(i), {{1.0 + 2.0 * (i - 1), 1.0}, 0.0}, "", {}});
  w.person = {"Alice", "pt5"};
  w.doors.push_back({"hall", {{{5.9, 0.0}, {6.1, 0.0}, {6.1, 2.0}, {5.9, 2.0}}}, true, {}, {}});
  w.scenes.push_back({"table", "pt2", {"ptr1", "rotr1", {0.60, 0.0, 0.80}, {}}, "", {}});
  world::Item pill;
  pill.name = "migralgine";
  pill.label = "migraine tablets";
  pill.scene = "table";
  pill.waypoint = "pt2";
  pill.approach = {"ptr2", "rotr2", {0.70, 0.05, 0.75}, {}};
  w.items.push_back(pill);
  return w;
}

inline Duration ms(long long n) { return std::chrono::milliseconds(n); }
inline Duration seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}
inline double to_seconds(Duration d) { return std::chrono::duration<double>(d).count(); }

// A SimRobot on its own, on a 10 ms simulated clock, recording the events it sends.
struct Bench {
  explicit Bench(world::World w = corridor()) : world(std::move(w)), planner(world), robot(world, planner) {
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
