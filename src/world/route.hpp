#pragma once
// Routes for the mobile base on the occupancy grid: obstacles inflated by the robot's radius,
// forbidden zones and closed doors blocked. The same planner decides which waypoints are
// connected for the PDDL problem (extract.hpp) and drives the simulated base.
//
// The search is A* on the 8-connected grid (octile distance; a diagonal step needs both cells
// beside it free, so a route never cuts a corner). The inflated grid and each door's cells are
// computed once in the constructor; route() copies the grid, blocks the closed doors and
// searches, so that a call costs about a millisecond on the example flat. route() is const and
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

class RoutePlanner {
 public:
  // Inflates the map once; `world` must outlive the planner.
  explicit RoutePlanner(const World& world);

  // The shortest collision-free route with the given doors closed (other doors open, whatever
  // the world file says); nullopt when there is none, or when either end is outside the grid or
  // on a blocked cell. The polyline starts at `from`, ends at `to` and keeps only the cells where
  // the route turns; length_m is the polyline's length. Unknown door names are ignored.
  std::optional<Route> route(Point2 from, Point2 to, const std::set<std::string>& closed_doors) const;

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
  std::shared_ptr<const Impl> impl_;
};

// The shortest distance from `p` to the polyline.
double distance_to_polyline(Point2 p, const std::vector<Point2>& line);

}  // namespace midas::world
