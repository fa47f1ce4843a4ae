#pragma once
// What the robot believes of its home beyond what it sees of itself, and the planning state built
// from it. The robot knows its own pose, arm, clamp and what it holds; of the rest it knows what
// the world file says until it observes otherwise: a drive that meets a closed door, a look that
// does not find an item, a door sensor's report. The supervisor updates the belief from those
// observations and plans from it (docs/supervisor.md).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "world/connectivity.hpp"
#include "world/home_graph.hpp"
#include "world/world_model.hpp"

namespace midas::robot {
struct RobotState;
}

namespace midas::supervisor {

struct Belief {
  explicit Belief(const world::World& world);  // as the world file describes the home

  std::set<std::string> closed_doors;
  std::set<std::string> stuck_doors;  // found not to open (closed too): no plan opens them
  std::map<std::string, std::string> item_scene;           // believed scene ("": nowhere known)
  std::map<std::string, std::vector<std::string>> not_in;  // scenes looked in, in vain
  std::set<std::string> handled;                           // items the gripper has held

  // `item` was not on the scene it was believed on: remember that, and believe it on the nearest
  // scene not yet looked in (by drive time from waypoint `from` over the connections believed
  // open). Returns that scene; "" when every scene has been looked in.
  std::string not_found(const std::string& item, const world::World& world, const world::Connectivity& paths,
                        const std::string& from);
};

// The robot's situation and belief to plan from, as plain data; write_state() puts it into the
// home graph, whose binding gives the problem's facts.
struct PlanningState {
  std::string base_at;                         // the waypoint the base stands at; empty: `here`
  std::optional<world::VirtualWaypoint> here;  // stopped between two waypoints
  std::string arm_position, arm_rotation;      // the arm's named pose; empty between poses
  bool gripper_open = false;
  std::string holding;  // the item in the gripper; empty for none
  struct Item {
    enum class Where { Waypoint, Scene, Person, Held, Nowhere };
    std::string name;
    Where where = Where::Nowhere;
    std::string waypoint, scene;
  };
  std::vector<Item> items;
  std::set<std::string> closed_doors;  // believed closed; the other doors open
  std::set<std::string> stuck_doors;   // believed closed for good: not openable
  // Facts of the plan's state that the home graph does not hold, known from the actions carried
  // out (the camera recognised the chosen item): kept for the next plan.
  std::vector<std::string> carried;
};

// The state to plan from: the robot's own state as `seen` shows it (pose, arm, clamp, what it
// holds and has handled), the items it has not handled where it believes them (all items where
// they are, with `truth`: to check a goal in the world), the doors as it believes them. A robot
// stopped between waypoints stands on a virtual waypoint linked to both ends of the connection it
// was driving along, from `last_waypoint` towards `move_target`.
PlanningState planning_state(const world::World& world, const world::Connectivity& paths, const Belief& belief,
                             const robot::RobotState& seen, const std::string& last_waypoint,
                             const std::string& move_target, bool truth = false);

// Writes the state into the home graph (the doors, the base, the arm, the gripper, every item).
void write_state(world::HomeGraph& graph, const world::World& world, const PlanningState& state);

}  // namespace midas::supervisor
