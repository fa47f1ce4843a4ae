#include "world/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "world/occupancy_map.hpp"

namespace midas::world {

// Why a cell is blocked, in the order why_blocked() reports it.
enum : std::uint8_t { kFree = 0, kObstacle = 1, kForbidden = 2 };

struct RoutePlanner::Impl {
  const World* world = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> base;       // kFree, kObstacle (after inflation) or kForbidden
  std::vector<int> forbidden_zone;      // per cell: index of the zone that blocks it, or -1
  std::vector<std::vector<std::size_t>> door_cells;  // per door of world->doors
};

namespace {

// Marks every cell within `radius` cells (centre to centre) of an occupied cell. Only occupied
// cells with a free 4-neighbour can reach a free cell first, so the others are skipped.
std::vector<std::uint8_t> inflate(const OccupancyGrid& map, double radius_cells) {
  int w = map.width, h = map.height;
  std::vector<std::uint8_t> out(map.occupied.begin(), map.occupied.end());
  int r = static_cast<int>(std::floor(radius_cells));
  double r2 = radius_cells * radius_cells;
  std::vector<std::pair<int, int>> disc;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= r2 && (dx || dy)) disc.emplace_back(dx, dy);
  if (disc.empty()) return out;
  auto occ = [&](int c, int row) { return map.occupied[static_cast<std::size_t>(row) * w + c] != 0; };
  for (int row = 0; row < h; ++row)
    for (int c = 0; c < w; ++c) {
      if (!occ(c, row)) continue;
      bool edge = (c > 0 && !occ(c - 1, row)) || (c + 1 < w && !occ(c + 1, row)) || (row > 0 && !occ(c, row - 1)) ||
                  (row + 1 < h && !occ(c, row + 1));
      if (!edge) continue;
      for (auto [dx, dy] : disc) {
        int x = c + dx, y = row + dy;
        if (x >= 0 && y >= 0 && x < w && y < h) out[static_cast<std::size_t>(y) * w + x] = 1;
      }
    }
  return out;
}

double dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

RoutePlanner::RoutePlanner(const World& world) {
  auto impl = std::make_shared<Impl>();
  impl->world = &world;
  const OccupancyGrid& map = world.map;
  impl->width = map.width;
  impl->height = map.height;
  std::size_t n = static_cast<std::size_t>(map.width) * map.height;
  if (map.occupied.size() == n && n > 0) {
    impl->base = inflate(map, world.robot.radius_m / map.resolution_m);
  } else {
    impl->base.assign(n, kObstacle);
  }
  impl->forbidden_zone.assign(n, -1);
  for (std::size_t z = 0; z < world.forbidden.size(); ++z)
    for (std::size_t i : cells_inside(map, world.forbidden[z].area)) {
      if (impl->base[i] == kFree) impl->base[i] = kForbidden;
      if (impl->forbidden_zone[i] < 0) impl->forbidden_zone[i] = static_cast<int>(z);
    }
  for (const Door& d : world.doors) impl->door_cells.push_back(cells_inside(map, d.area));
  impl_ = std::move(impl);
}

std::set<std::string> RoutePlanner::closed_doors() const {
  std::set<std::string> out;
  for (const Door& d : impl_->world->doors)
    if (!d.open) out.insert(d.name);
  return out;
}

std::vector<std::uint8_t> RoutePlanner::blocked_grid(const std::set<std::string>& closed) const {
  std::vector<std::uint8_t> g(impl_->base.size());
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = impl_->base[i] != kFree;
  const auto& doors = impl_->world->doors;
  for (std::size_t d = 0; d < doors.size(); ++d)
    if (closed.count(doors[d].name))
      for (std::size_t i : impl_->door_cells[d]) g[i] = 1;
  return g;
}

std::string RoutePlanner::why_blocked(Point2 p, const std::set<std::string>& closed) const {
  const World& w = *impl_->world;
  auto cell = cell_at(w.map, p);
  if (!cell || impl_->base.empty()) return "outside the map";
  std::size_t i = static_cast<std::size_t>(cell->row) * impl_->width + cell->col;
  if (impl_->base[i] == kObstacle) return "in an obstacle (inflated by the robot's radius)";
  if (impl_->forbidden_zone[i] >= 0) return "in forbidden zone '" + w.forbidden[impl_->forbidden_zone[i]].name + "'";
  for (std::size_t d = 0; d < w.doors.size(); ++d)
    if (closed.count(w.doors[d].name) &&
        std::binary_search(impl_->door_cells[d].begin(), impl_->door_cells[d].end(), i))
      return "in closed door '" + w.doors[d].name + "'";
  return "";
}

bool RoutePlanner::is_free(Point2 p, const std::set<std::string>& closed) const { return why_blocked(p, closed).empty(); }

std::optional<Route> RoutePlanner::route(Point2 from, Point2 to, const std::set<std::string>& closed) const {
  const OccupancyGrid& map = impl_->world->map;
  auto start = cell_at(map, from), goal = cell_at(map, to);
  if (!start || !goal || impl_->base.empty()) return std::nullopt;
  const int w = impl_->width, h = impl_->height;
  std::vector<std::uint8_t> blocked = blocked_grid(closed);
  auto index = [w](int c, int r) { return static_cast<std::size_t>(r) * w + c; };
  std::size_t s = index(start->col, start->row), g = index(goal->col, goal->row);
  if (blocked[s] || blocked[g]) return std::nullopt;

  // A* in cell units: straight steps cost 1, diagonal ones sqrt(2); the octile distance is
  // admissible and consistent, so a cell is final when it is first popped.
  constexpr double kDiag = 1.4142135623730951;
  auto octile = [&](std::size_t i) {
    int dx = std::abs(static_cast<int>(i % w) - goal->col), dy = std::abs(static_cast<int>(i / w) - goal->row);
    return std::max(dx, dy) + (kDiag - 1) * std::min(dx, dy);
  };
  std::vector<double> cost(blocked.size(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(blocked.size(), std::numeric_limits<std::uint32_t>::max());
  using Entry = std::pair<double, std::uint32_t>;  // f, cell
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[s] = 0;
  open.emplace(octile(s), static_cast<std::uint32_t>(s));
  static constexpr int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  bool found = false;
  while (!open.empty()) {
    auto [f, cur] = open.top();
    open.pop();
    if (blocked[cur] == 2) continue;  // already expanded (2 marks a closed cell)
    blocked[cur] = 2;
    if (cur == g) {
      found = true;
      break;
    }
    int c = static_cast<int>(cur % w), r = static_cast<int>(cur / w);
    for (int k = 0; k < 8; ++k) {
      int nc = c + dc[k], nr = r + dr[k];
      if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
      std::size_t ni = index(nc, nr);
      if (blocked[ni] == 1) continue;
      if (k >= 4 && (blocked[index(nc, r)] == 1 || blocked[index(c, nr)] == 1)) continue;  // no corner cutting
      double ng = cost[cur] + (k >= 4 ? kDiag : 1.0);
      if (ng < cost[ni]) {
        cost[ni] = ng;
        parent[ni] = cur;
        open.emplace(ng + octile(ni), static_cast<std::uint32_t>(ni));
      }
    }
  }
  if (!found) return std::nullopt;

  std::vector<Cell> cells;
  for (std::size_t i = g;; i = parent[i]) {
    cells.push_back(Cell{static_cast<int>(i % w), static_cast<int>(i / w)});
    if (i == s) break;
  }
  std::reverse(cells.begin(), cells.end());
  Route out;
  out.points.push_back(from);
  // Keep a cell only where the direction of travel changes.
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    int ax = cells[i].col - cells[i - 1].col, ay = cells[i].row - cells[i - 1].row;
    int bx = cells[i + 1].col - cells[i].col, by = cells[i + 1].row - cells[i].row;
    if (ax != bx || ay != by) out.points.push_back(cell_centre(map, cells[i]));
  }
  out.points.push_back(to);
  for (std::size_t i = 1; i < out.points.size(); ++i) out.length_m += dist(out.points[i - 1], out.points[i]);
  return out;
}

double distance_to_polyline(Point2 p, const std::vector<Point2>& line) {
  if (line.empty()) return std::numeric_limits<double>::infinity();
  double best = dist(p, line.front());
  for (std::size_t i = 1; i < line.size(); ++i) {
    Point2 a = line[i - 1], b = line[i];
    double vx = b.x - a.x, vy = b.y - a.y, len2 = vx * vx + vy * vy;
    double t = len2 > 0 ? std::clamp(((p.x - a.x) * vx + (p.y - a.y) * vy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, dist(p, Point2{a.x + t * vx, a.y + t * vy}));
  }
  return best;
}

}  // namespace midas::world
