#include "world/connectivity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace midas::world {

std::vector<std::string> doors_crossed(const World& world, const std::vector<Point2>& line, double step_m) {
  std::vector<std::string> out;
  if (line.empty() || world.doors.empty()) return out;
  if (!(step_m > 0)) step_m = 0.05;
  auto visit = [&](Point2 p) {
    for (const Door& d : world.doors)
      if (inside(d.area, p) && std::find(out.begin(), out.end(), d.name) == out.end()) out.push_back(d.name);
  };
  visit(line.front());
  for (std::size_t i = 1; i < line.size(); ++i) {
    Point2 a = line[i - 1], b = line[i];
    double len = std::hypot(b.x - a.x, b.y - a.y);
    int n = static_cast<int>(std::ceil(len / step_m));
    for (int k = 1; k <= n; ++k) {
      double t = static_cast<double>(k) / n;
      visit({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

bool reaches_handle(const Door& door, Point2 p) {
  if (!door.openable) return false;
  Point2 c = door.centre();
  return std::hypot(p.x - c.x, p.y - c.y) <= door.handle_reach_m + 1e-9;
}

int drive_time(const World& world, double length_m) {
  double t = std::ceil(length_m / world.robot.speed_m_s - 1e-9);
  return t < 1 ? 1 : t > 1e9 ? 1'000'000'000 : static_cast<int>(t);
}

Connectivity connect_waypoints(const World& world, const RoutePlanner& planner,
                               const std::optional<std::set<std::string>>& closed_doors) {
  std::set<std::string> closed = closed_doors ? *closed_doors : planner.closed_doors();
  const auto& wps = world.waypoints;
  std::vector<std::vector<std::optional<Connection>>> forward(wps.size(), std::vector<std::optional<Connection>>(wps.size()));
  Connectivity out;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    // One batch of searches from each waypoint to those after it.
    std::vector<Point2> later;
    for (std::size_t j = i + 1; j < wps.size(); ++j) later.push_back(wps[j].pose.at);
    std::vector<std::optional<Route>> found = planner.routes(wps[i].pose.at, later, closed);
    for (std::size_t j = i + 1; j < wps.size(); ++j) {
      std::optional<Route>& r = found[j - i - 1];
      if (!r) {
        out.unreachable.emplace_back(wps[i].name, wps[j].name);
        continue;
      }
      // The nearest third waypoint within the via radius, if any, takes the trip over.
      double best = std::numeric_limits<double>::infinity();
      std::size_t via = wps.size();
      for (std::size_t k = 0; k < wps.size(); ++k) {
        if (k == i || k == j) continue;
        double d = distance_to_polyline(wps[k].pose.at, r->points);
        if (d < world.via_radius_m && d < best) best = d, via = k;
      }
      if (via < wps.size()) {
        out.via.push_back({wps[i].name, wps[j].name, wps[via].name});
        continue;
      }
      std::vector<std::string> doors = doors_crossed(world, r->points);
      if (doors.size() > 1) {
        std::vector<std::string> entry = {wps[i].name, wps[j].name};
        entry.insert(entry.end(), doors.begin(), doors.end());
        out.many_doors.push_back(std::move(entry));
        continue;
      }
      int t = drive_time(world, r->length_m);
      std::vector<Point2> back(r->points.rbegin(), r->points.rend());
      forward[i][j] = Connection{wps[i].name, wps[j].name, r->length_m, t, r->points, doors};
      forward[j][i] = Connection{wps[j].name, wps[i].name, r->length_m, t, std::move(back), doors};
    }
  }
  for (auto& row : forward)
    for (auto& c : row)
      if (c) out.paths.push_back(std::move(*c));
  return out;
}

}  // namespace midas::world
