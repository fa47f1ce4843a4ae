#pragma once
// The PDDL problem from the world model and a request: the initial state (objects, positions,
// approach poses, the clamp, the path graph and drive times read off the map) and the goal.
// The domain is examples/sam/domain.pddl (`sam`).
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "world/route.hpp"
#include "world/world_model.hpp"

namespace midas::world {

// One direction of a drivable pair of waypoints.
struct Connection {
  std::string from, to;
  double length_m = 0;
  int drive_time_s = 1;        // ceil(length / speed), at least 1: the move's action cost
  std::vector<Point2> route;   // the polyline the base drives
};

// The path graph of the waypoints with a set of doors closed.
struct Connectivity {
  std::vector<Connection> paths;  // both directions, in waypoint order (from, then to)
  // Pairs (first < second in waypoint order) that can reach each other directly only through a
  // third waypoint: {a, b, c} means the route a-b passes within the via radius of c.
  std::vector<std::vector<std::string>> via;
  // Pairs with no route at all.
  std::vector<std::pair<std::string, std::string>> unreachable;
};

// Plans a route for every pair of waypoints. `closed_doors`: nullopt takes the world file's.
Connectivity connect_waypoints(const World& world, const RoutePlanner& planner,
                               const std::optional<std::set<std::string>>& closed_doors = std::nullopt);

// The drive time for a route of `length_m` at the robot's speed.
int drive_time(const World& world, double length_m);

// A goal read from a request (see parse_goal).
struct Goal {
  std::string pddl;          // the goal formula, e.g. "(position migralgine pt5)"
  std::string problem_name;  // a PDDL name made from the request
  std::string request;       // as given
};

// Reads a request, case-insensitively:
//   "bring X to the person" / "bring X to me"            -> (position X <person's waypoint>)
//   "hand X to the person" / "give X to me" / "bring X to my mouth" -> (person-holds X)
//   "put X on S" / "put X in S"                          -> (in-scene X S)
//   "(...)"                                              -> that PDDL goal, passed through
// X is an item's name or label and S a scene's name, either optionally after "the". Throws
// InputError located at field "goal" (column = where in the request) for anything else,
// listing the known items or scenes when a name is unknown.
Goal parse_goal(const World& world, std::string_view request);

// The problem's PDDL text: deterministic (world-file order for objects, waypoint order for paths).
std::string write_problem(const World& world, const Connectivity& connectivity, const Goal& goal);

// All three: connectivity with the given (or the world's) closed doors, goal, problem text.
std::string extract_problem(const World& world, std::string_view request,
                            const std::optional<std::set<std::string>>& closed_doors = std::nullopt);

}  // namespace midas::world
