#pragma once
// Routes for the mobile base on the occupancy grid: obstacles inflated by the robot's radius,
// forbidden zones and closed doors blocked. The same planner decides which waypoints are
// connected for the PDDL problem (extract.hpp) and drives the simulated base.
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
  // the world file says); nullopt when there is none.
  std::optional<Route> route(Point2 from, Point2 to, const std::set<std::string>& closed_doors) const;

  // The doors closed in the world file.
  std::set<std::string> closed_doors() const;
};

}  // namespace midas::world
