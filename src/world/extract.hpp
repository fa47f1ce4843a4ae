#pragma once
// The PDDL problem from the world model and a request: the initial state (objects, positions,
// approach poses, the clamp, the path graph and drive times read off the map) and the goal.
// The domain is examples/sam/domain.pddl (`sam`).
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "world/occupancy_map.hpp"  // inside()
#include "world/route.hpp"
#include "world/world_model.hpp"

namespace midas::world {

// One direction of a drivable pair of waypoints.
struct Connection {
  std::string from, to;
  double length_m = 0;
  int drive_time_s = 1;        // ceil(length / speed), at least 1: the move's action cost
  std::vector<Point2> route;   // the polyline the base drives
  // The doors the route crosses (the robot's centre enters the door's polygon), in route order.
  // None: a (path from to); one: a (path-through from to door). A route through two or more
  // doors gets no fact (Connectivity::many_doors): the domain's moves need at most one door.
  std::vector<std::string> doors;
};

// The path graph of the waypoints with a set of doors closed.
struct Connectivity {
  std::vector<Connection> paths;  // both directions, in waypoint order (from, then to)
  // Pairs (first < second in waypoint order) that can reach each other directly only through a
  // third waypoint: {a, b, c} means the route a-b passes within the via radius of c.
  std::vector<std::vector<std::string>> via;
  // Pairs with no route at all.
  std::vector<std::pair<std::string, std::string>> unreachable;
  // Pairs whose route crosses two or more doors: {a, b, door1, door2, ...} (first < second).
  std::vector<std::vector<std::string>> many_doors;
};

// The doors a polyline crosses by the route planner's rule (a point of it, sampled every
// `step_m`, lies inside the door's polygon), in the order met.
std::vector<std::string> doors_crossed(const World& world, const std::vector<Point2>& line, double step_m = 0.05);

// The robot's actual situation, when it is not what the world file says (replanning): the
// dynamic facts as now observed and believed, which doors are believed closed, and where the
// base stopped when that is between two waypoints.
struct VirtualWaypoint {
  std::string name = "here";
  std::vector<Connection> links;     // from `name` to the ends of the connection it stopped on
  std::vector<std::string> handles;  // the doors whose handle the arm reaches from there
};
struct ProblemState {
  // (mobile-base ..), (arm-pose ..), (clamp-open)/(not-clamp-open), (clamp-holds ..), (position ..),
  // (in-scene ..), (person-holds ..): the facts that change. Items in a scene are selectable there.
  std::vector<std::string> facts;
  std::set<std::string> closed_doors;  // believed closed: (door-closed d), the others (door-open d)
  std::optional<VirtualWaypoint> here;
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

// A door's state as the domain's fact: "(door-open kitchen-door)" or "(door-closed kitchen-door)".
// The problem's init and the supervisor's observations of door sensors both say it this way.
std::string door_fact(const std::string& door, bool open);

// The predicates whose facts the world model writes (what the robot observes or knows of its
// home). A domain's other predicates are the execution's own record (evt-selected-object: the
// camera has recognised the chosen item), known only from the actions carried out.
bool observed_predicate(std::string_view name);

// The problem's PDDL text: deterministic (world-file order for objects, waypoint order for paths).
// Without `state` the initial state is the world file's; with it, the dynamic facts and the doors
// are the state's (the static ones, approach poses, scenes, paths, still come from the world).
std::string write_problem(const World& world, const Connectivity& connectivity, const Goal& goal,
                          const ProblemState* state = nullptr);

// The door-handle facts' waypoints: those within the door's handle reach of its centre (none for
// a door the arm cannot open).
bool reaches_handle(const Door& door, Point2 p);

// All three: connectivity with the given (or the world's) closed doors, goal, problem text.
std::string extract_problem(const World& world, std::string_view request,
                            const std::optional<std::set<std::string>>& closed_doors = std::nullopt);

}  // namespace midas::world
