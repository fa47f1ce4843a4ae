#pragma once
// Routes for the mobile base on the occupancy grid: obstacles inflated by the robot's radius,
// forbidden zones and closed doors blocked. The same planner decides which waypoints are
// connected for the home graph (connectivity.hpp) and drives the simulated base.
//
// The search is A* on the 8-connected grid (octile distance; a diagonal step needs both cells
// beside it free, so a route never cuts a corner). The inflated grid and each door's cells are
// computed once, by the first call that needs them (a robot whose first action is not a drive
// starts without waiting for them); route() copies the grid, blocks the closed doors and
// searches, so that a call costs about a millisecond on the example flat (routes() searches
// from one start to many goals on buffers it keeps between them). route() is const and
// keeps no state between calls: several threads may call it at once.
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "world/world_model.hpp"

namespace midas::world {

struct Route {
  std::vector<Point2> points;  // from the start to the goal, in the map frame
  double length_m = 0;
};

// The base moving closer to a point (an item out of the arm's reach): see RoutePlanner::approach.
struct Approach {
  // The shortest route to a place where the base's centre is within the distance asked of the
  // target (a cell's centre, or the start itself: one point, 0 m); nullopt when there is none.
  std::optional<Route> route;
  // Without a route: the place the base can reach nearest to the target, its distance to the
  // target, and what lies between them, first along the straight line from there.
  Point2 closest;
  double closest_m = 0;
  enum class Blocker { None, Obstacle, Forbidden, Door, Outside };
  Blocker blocker = Blocker::None;
  std::string blocker_name;  // the forbidden zone or the door
};

class RoutePlanner {
 public:
  // The map is inflated at the first call that needs it; `world` must outlive the planner.
  explicit RoutePlanner(const World& world);

  // The shortest collision-free route with the given doors closed (other doors open, whatever
  // the world file says); nullopt when there is none, or when either end is outside the grid or
  // on a blocked cell. The polyline starts at `from`, ends at `to` and keeps only the cells where
  // the route turns; length_m is the polyline's length. Unknown door names are ignored.
  std::optional<Route> route(Point2 from, Point2 to, const std::set<std::string>& closed_doors) const;

  // route(from, t, closed_doors) for each t of `to`, in order: the searches share their buffers
  // (the grid with the doors closed, the costs, the heap), which one route() call allocates anew.
  std::vector<std::optional<Route>> routes(Point2 from, const std::vector<Point2>& to,
                                           const std::set<std::string>& closed_doors) const;

  // The shortest collision-free route (as route()) from `from` to any place whose distance to
  // `target` is at most `within`, e.g. to bring an item into the arm's reach; the target itself
  // may lie on a blocked cell (a book on a shelf). Without such a route, where the base gets
  // closest and what stops it.
  Approach approach(Point2 from, Point2 target, double within, const std::set<std::string>& closed_doors) const;

  // The doors closed in the world file.
  std::set<std::string> closed_doors() const;

  // Whether the base may stand at `p` (its cell is inside the grid and free after inflation,
  // outside forbidden zones and outside the closed doors).
  bool is_free(Point2 p, const std::set<std::string>& closed_doors) const;

  // Why the base may not stand at `p`: "outside the map", "in an obstacle (inflated by the
  // robot's radius)", "in forbidden zone NAME", "in closed door NAME"; empty when it may.
  std::string why_blocked(Point2 p, const std::set<std::string>& closed_doors) const;

  // The base's grid with the given doors closed: 1 = blocked (row-major from the top, as
  // OccupancyGrid::occupied). For drawing and tests.
  std::vector<std::uint8_t> blocked_grid(const std::set<std::string>& closed_doors) const;

 private:
  struct Impl;
  struct Lazy;
  const Impl& impl() const;  // built once, whichever thread asks first
  std::shared_ptr<Lazy> lazy_;
};

// RoutePlanner(world).why_blocked(p, closed_doors), without inflating the whole map: only the
// cells within the robot's radius of `p` are looked at. For checking a few points, such as the
// world file's waypoints while it is read.
std::string why_blocked(const World& world, Point2 p, const std::set<std::string>& closed_doors);

// The shortest distance from `p` to the polyline.
double distance_to_polyline(Point2 p, const std::vector<Point2>& line);

}  // namespace midas::world
