#include "world/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <functional>

#include "world/occupancy_map.hpp"

namespace midas::world {

// Why a cell is blocked, in the order why_blocked() reports it.
enum : std::uint8_t { kFree = 0, kObstacle = 1, kForbidden = 2 };

struct RoutePlanner::Impl {
  const World* world = nullptr;
  int width = 0, height = 0;
  std::vector<std::uint8_t> base;       // kFree, kObstacle (after inflation) or kForbidden
  std::vector<std::uint8_t> blocked;    // base as 0 (free) / 1 (blocked), copied by each route()
  std::vector<int> forbidden_zone;      // per cell: index of the zone that blocks it, or -1
  std::vector<std::vector<std::size_t>> door_cells;  // per door of world->doors, sorted

  // A coarse graph to answer "no route" without searching the whole grid: regions are the
  // connected parts of the free cells outside every door; doors join the regions beside them
  // and the doors they touch. Its joins are generous (any 8-neighbour counts, overlapping doors
  // join), so when it says two cells are apart they are apart on the grid; otherwise A* decides.
  std::vector<int> region;                       // per cell, -1 when blocked or in a door
  std::vector<std::vector<int>> region_doors;    // per region: the doors beside it
  std::vector<std::vector<int>> door_regions;    // per door: the regions beside its free cells
  std::vector<std::vector<int>> door_doors;      // per door: the doors it touches or overlaps

  void build_regions();
  // The doors whose area holds cell i.
  std::vector<int> doors_at(std::size_t i) const;
  bool may_connect(std::size_t s, std::size_t g, const std::set<std::string>& closed) const;
};

namespace {

// The squared distance transform of one line (Felzenszwalb and Huttenlocher's lower envelope of
// parabolas): d[q] = min over p of (q - p)^2 + f[p].
void distance_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    // z[0] is -infinity, so the search for the parabola that q's one cuts stops at k = 0.
    double s = 0;
    for (;; --k) {
      int p = v[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
      if (s > z[k]) break;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

// Marks every cell whose centre lies within `radius` cells of an occupied cell's centre, from the
// exact Euclidean distance transform: linear in the grid whatever the radius.
std::vector<std::uint8_t> inflate(const OccupancyGrid& map, double radius_cells) {
  const int w = map.width, h = map.height;
  std::vector<std::uint8_t> out(map.occupied.begin(), map.occupied.end());
  if (radius_cells < 1) return out;  // no other cell centre is that close
  // Far stands for "no occupied cell on this line"; kept finite so that the arithmetic stays exact.
  const double far = 4.0 * (double(w) * w + double(h) * h) + 1;
  std::vector<double> grid(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) grid[i] = out[i] ? 0 : far;
  int longest = std::max(w, h);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  f.resize(h), d.resize(h);
  for (int c = 0; c < w; ++c) {
    for (int r = 0; r < h; ++r) f[r] = grid[static_cast<std::size_t>(r) * w + c];
    distance_1d(f, d, v, z);
    for (int r = 0; r < h; ++r) grid[static_cast<std::size_t>(r) * w + c] = d[r];
  }
  f.resize(w), d.resize(w);
  const double r2 = radius_cells * radius_cells;
  for (int r = 0; r < h; ++r) {
    std::copy_n(grid.begin() + static_cast<std::ptrdiff_t>(r) * w, w, f.begin());
    distance_1d(f, d, v, z);
    for (int c = 0; c < w; ++c)
      if (d[c] < far && d[c] <= r2) out[static_cast<std::size_t>(r) * w + c] = 1;
  }
  return out;
}

double dist(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The polyline of a path of cells from `from` to `to`, keeping only the cells where the
// direction of travel changes.
Route polyline(const OccupancyGrid& map, Point2 from, const std::vector<Cell>& cells, Point2 to) {
  Route out;
  out.points.push_back(from);
  for (std::size_t i = 1; i + 1 < cells.size(); ++i) {
    int ax = cells[i].col - cells[i - 1].col, ay = cells[i].row - cells[i - 1].row;
    int bx = cells[i + 1].col - cells[i].col, by = cells[i + 1].row - cells[i].row;
    if (ax != bx || ay != by) out.points.push_back(cell_centre(map, cells[i]));
  }
  out.points.push_back(to);
  for (std::size_t i = 1; i < out.points.size(); ++i) out.length_m += dist(out.points[i - 1], out.points[i]);
  return out;
}

// The cells of a search's path ending at `goal`, from its start.
std::vector<Cell> path_to(std::size_t goal, const std::vector<std::uint32_t>& parent, int width) {
  std::vector<Cell> cells;
  for (std::size_t i = goal;; i = parent[i]) {
    cells.push_back(Cell{static_cast<int>(i % width), static_cast<int>(i / width)});
    if (parent[i] == std::numeric_limits<std::uint32_t>::max()) break;
  }
  std::reverse(cells.begin(), cells.end());
  return cells;
}

// The buffers of a grid search, kept between the searches of RoutePlanner::routes(): the costs
// and parents are as large as the grid (hundreds of kilobytes on a flat's map), too large to
// allocate and clear for each of a few dozen searches.
struct GridSearch {
  using Entry = std::pair<double, std::uint32_t>;  // f, cell
  std::vector<std::uint8_t> blocked;  // 0 free, 1 blocked, 2 expanded
  std::vector<double> cost;
  std::vector<std::uint32_t> parent;
  std::vector<Entry> open;  // a binary heap, smallest f on top (as std::priority_queue keeps it)
};

// A* on the grid in cell units, 8-connected: straight steps cost 1, diagonal ones sqrt(2), no
// corner cutting. `estimate(cell)` must be admissible and consistent, so that a cell is final
// when it is first popped; `arrived(cell)` is asked of each cell expanded, in order, and ends the
// search when it says so. `grid` holds 0 (free) and 1 (blocked). Returns the cell it arrived at,
// with `search.parent` leading back to `start`, or nullopt.
template <class Estimate, class Arrived>
std::optional<std::size_t> grid_astar(const std::vector<std::uint8_t>& grid, int w, int h, std::size_t start,
                                      GridSearch& search, Estimate estimate, Arrived arrived) {
  constexpr double kDiag = 1.4142135623730951;
  auto index = [w](int c, int r) { return static_cast<std::size_t>(r) * w + c; };
  std::vector<std::uint8_t>& blocked = search.blocked;
  blocked.assign(grid.begin(), grid.end());
  std::vector<double>& cost = search.cost;
  cost.assign(grid.size(), std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t>& parent = search.parent;
  parent.assign(grid.size(), std::numeric_limits<std::uint32_t>::max());
  std::vector<GridSearch::Entry>& open = search.open;
  open.clear();
  const std::greater<> later;  // the heap's order: the entry with the smallest f is taken first
  auto push = [&](double f, std::size_t cell) {
    open.emplace_back(f, static_cast<std::uint32_t>(cell));
    std::push_heap(open.begin(), open.end(), later);
  };
  cost[start] = 0;
  push(estimate(start), start);
  static constexpr int dc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int dr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    std::uint32_t cur = open.back().second;
    open.pop_back();
    if (blocked[cur] == 2) continue;  // already expanded
    blocked[cur] = 2;
    if (arrived(static_cast<std::size_t>(cur))) return cur;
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
        push(ng + estimate(ni), ni);
      }
    }
  }
  return std::nullopt;
}

// Whether an occupied cell's centre lies within `radius_cells` of cell (c, r)'s centre: inflate()'s
// rule for one cell.
bool near_occupied(const OccupancyGrid& map, int c, int r, double radius_cells) {
  if (radius_cells < 1) return map.occupied[static_cast<std::size_t>(r) * map.width + c] != 0;
  const double r2 = radius_cells * radius_cells;
  const int reach = static_cast<int>(std::floor(radius_cells));
  for (int rr = std::max(0, r - reach); rr <= std::min(map.height - 1, r + reach); ++rr)
    for (int cc = std::max(0, c - reach); cc <= std::min(map.width - 1, c + reach); ++cc)
      if (map.occupied[static_cast<std::size_t>(rr) * map.width + cc] &&
          double(rr - r) * (rr - r) + double(cc - c) * (cc - c) <= r2)
        return true;
  return false;
}

// What why_blocked() says of a cell inside the map: `obstacle` is whether the inflated map blocks
// it, `zone` the first forbidden zone holding it (or -1), `in_door(d)` whether door d covers it.
template <class InDoor>
std::string blocked_reason(const World& w, bool obstacle, int zone, InDoor in_door, const std::set<std::string>& closed) {
  if (obstacle) return "in an obstacle (inflated by the robot's radius)";
  if (zone >= 0) return "in forbidden zone '" + w.forbidden[zone].name + "'";
  for (std::size_t d = 0; d < w.doors.size(); ++d)
    if (closed.count(w.doors[d].name) && in_door(d)) return "in closed door '" + w.doors[d].name + "'";
  return "";
}

}  // namespace

// The grid behind the planner and when it was built (copies of a planner share both).
struct RoutePlanner::Lazy {
  const World* world = nullptr;
  std::once_flag built;
  std::shared_ptr<const Impl> impl;
};

RoutePlanner::RoutePlanner(const World& world) : lazy_(std::make_shared<Lazy>()) { lazy_->world = &world; }

const RoutePlanner::Impl& RoutePlanner::impl() const {
  std::call_once(lazy_->built, [this] {
    const World& world = *lazy_->world;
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
    impl->blocked.resize(n);
    for (std::size_t i = 0; i < n; ++i) impl->blocked[i] = impl->base[i] != kFree;
    impl->build_regions();
    lazy_->impl = std::move(impl);
  });
  return *lazy_->impl;
}

void RoutePlanner::Impl::build_regions() {
  const int w = width, h = height;
  const std::size_t n = base.size();
  std::vector<std::uint8_t> in_door(n, 0);
  for (const auto& cells : door_cells)
    for (std::size_t i : cells) in_door[i] = 1;
  auto free_cell = [&](int c, int r) { return base[static_cast<std::size_t>(r) * w + c] == kFree; };
  region.assign(n, -1);
  int regions = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (base[seed] != kFree || in_door[seed] || region[seed] >= 0) continue;
    region[seed] = regions;
    stack.push_back(seed);
    while (!stack.empty()) {
      std::size_t cur = stack.back();
      stack.pop_back();
      int c = static_cast<int>(cur % w), r = static_cast<int>(cur / w);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          int nc = c + dc, nr = r + dr;
          if ((!dc && !dr) || nc < 0 || nr < 0 || nc >= w || nr >= h || !free_cell(nc, nr)) continue;
          std::size_t ni = static_cast<std::size_t>(nr) * w + nc;
          if (in_door[ni] || region[ni] >= 0) continue;
          // As A*: no corner cutting, but a door's cell beside the step may be open, so it counts as free.
          if (dc && dr && (!free_cell(nc, r) || !free_cell(c, nr))) continue;
          region[ni] = regions;
          stack.push_back(ni);
        }
    }
    ++regions;
  }
  region_doors.assign(regions, {});
  door_regions.assign(door_cells.size(), {});
  door_doors.assign(door_cells.size(), {});
  auto add = [](std::vector<int>& v, int x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (std::size_t d = 0; d < door_cells.size(); ++d)
    for (std::size_t i : door_cells[d]) {
      if (base[i] != kFree) continue;
      int c = static_cast<int>(i % w), r = static_cast<int>(i / w);
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          int nc = c + dc, nr = r + dr;
          if (nc < 0 || nr < 0 || nc >= w || nr >= h) continue;
          std::size_t ni = static_cast<std::size_t>(nr) * w + nc;
          if (region[ni] >= 0) {
            add(door_regions[d], region[ni]);
            add(region_doors[region[ni]], static_cast<int>(d));
          } else if (in_door[ni]) {
            for (int e : doors_at(ni))
              if (e != static_cast<int>(d)) add(door_doors[d], e), add(door_doors[e], static_cast<int>(d));
          }
        }
    }
}

std::vector<int> RoutePlanner::Impl::doors_at(std::size_t i) const {
  std::vector<int> out;
  for (std::size_t d = 0; d < door_cells.size(); ++d)
    if (std::binary_search(door_cells[d].begin(), door_cells[d].end(), i)) out.push_back(static_cast<int>(d));
  return out;
}

bool RoutePlanner::Impl::may_connect(std::size_t s, std::size_t g, const std::set<std::string>& closed) const {
  // Nodes: regions 0..R-1, then doors R..R+D-1. Closed doors are left out.
  const int regions = static_cast<int>(region_doors.size());
  std::vector<char> open_door(door_cells.size());
  for (std::size_t d = 0; d < door_cells.size(); ++d) open_door[d] = !closed.count(world->doors[d].name);
  auto nodes_of = [&](std::size_t i) {
    std::vector<int> out;
    if (region[i] >= 0) out.push_back(region[i]);
    for (int d : doors_at(i))
      if (open_door[d]) out.push_back(regions + d);
    return out;
  };
  std::vector<char> seen(static_cast<std::size_t>(regions) + door_cells.size(), 0);
  std::vector<int> todo = nodes_of(s);
  for (int x : todo) seen[x] = 1;
  std::vector<int> goal = nodes_of(g);
  while (!todo.empty()) {
    int x = todo.back();
    todo.pop_back();
    if (std::find(goal.begin(), goal.end(), x) != goal.end()) return true;
    auto visit = [&](int y) {
      if (!seen[y]) seen[y] = 1, todo.push_back(y);
    };
    if (x < regions) {
      for (int d : region_doors[x])
        if (open_door[d]) visit(regions + d);
    } else {
      for (int r : door_regions[x - regions]) visit(r);
      for (int e : door_doors[x - regions])
        if (open_door[e]) visit(regions + e);
    }
  }
  return false;
}

std::set<std::string> RoutePlanner::closed_doors() const {
  std::set<std::string> out;
  for (const Door& d : lazy_->world->doors)  // the world file's: no grid needed
    if (!d.open) out.insert(d.name);
  return out;
}

std::vector<std::uint8_t> RoutePlanner::blocked_grid(const std::set<std::string>& closed) const {
  const Impl& inflated = impl();
  std::vector<std::uint8_t> g = inflated.blocked;
  const auto& doors = inflated.world->doors;
  for (std::size_t d = 0; d < doors.size(); ++d)
    if (closed.count(doors[d].name))
      for (std::size_t i : inflated.door_cells[d]) g[i] = 1;
  return g;
}

std::string RoutePlanner::why_blocked(Point2 p, const std::set<std::string>& closed) const {
  const Impl& inflated = impl();
  const World& w = *inflated.world;
  auto cell = cell_at(w.map, p);
  if (!cell || inflated.base.empty()) return "outside the map";
  std::size_t i = static_cast<std::size_t>(cell->row) * inflated.width + cell->col;
  const auto& doors = inflated.door_cells;
  return blocked_reason(w, inflated.base[i] == kObstacle, inflated.forbidden_zone[i],
                        [&](std::size_t d) { return std::binary_search(doors[d].begin(), doors[d].end(), i); }, closed);
}

std::string why_blocked(const World& w, Point2 p, const std::set<std::string>& closed) {
  const OccupancyGrid& map = w.map;
  auto cell = cell_at(map, p);
  std::size_t n = static_cast<std::size_t>(map.width) * map.height;
  if (!cell || n == 0) return "outside the map";
  // A grid that does not match its size is all obstacle, as for the planner.
  bool obstacle = map.occupied.size() != n || near_occupied(map, cell->col, cell->row, w.robot.radius_m / map.resolution_m);
  // cells_inside() takes the cells whose centre is inside an area: the same test for this cell.
  Point2 centre = cell_centre(map, *cell);
  int zone = -1;
  for (std::size_t z = 0; z < w.forbidden.size() && zone < 0; ++z)
    if (w.forbidden[z].area.vertices.size() >= 3 && inside(w.forbidden[z].area, centre)) zone = static_cast<int>(z);
  return blocked_reason(w, obstacle, zone, [&](std::size_t d) {
    return w.doors[d].area.vertices.size() >= 3 && inside(w.doors[d].area, centre);
  }, closed);
}

bool RoutePlanner::is_free(Point2 p, const std::set<std::string>& closed) const { return why_blocked(p, closed).empty(); }

std::optional<Route> RoutePlanner::route(Point2 from, Point2 to, const std::set<std::string>& closed) const {
  return std::move(routes(from, {to}, closed).front());
}

std::vector<std::optional<Route>> RoutePlanner::routes(Point2 from, const std::vector<Point2>& to,
                                                       const std::set<std::string>& closed) const {
  const Impl& inflated = impl();
  std::vector<std::optional<Route>> out(to.size());
  const OccupancyGrid& map = inflated.world->map;
  auto start = cell_at(map, from);
  if (!start || inflated.base.empty()) return out;
  const int w = inflated.width, h = inflated.height;
  const std::vector<std::uint8_t> grid = blocked_grid(closed);
  auto index = [w](int c, int r) { return static_cast<std::size_t>(r) * w + c; };
  const std::size_t s = index(start->col, start->row);
  if (grid[s]) return out;
  GridSearch search;
  for (std::size_t t = 0; t < to.size(); ++t) {
    auto goal = cell_at(map, to[t]);
    if (!goal) continue;
    const std::size_t g = index(goal->col, goal->row);
    if (grid[g] || !inflated.may_connect(s, g, closed)) continue;  // apart: no need to search every cell
    // The octile distance is admissible and consistent for the grid's steps.
    constexpr double kDiag = 1.4142135623730951;
    auto octile = [&](std::size_t i) {
      int dx = std::abs(static_cast<int>(i % w) - goal->col), dy = std::abs(static_cast<int>(i / w) - goal->row);
      return std::max(dx, dy) + (kDiag - 1) * std::min(dx, dy);
    };
    if (grid_astar(grid, w, h, s, search, octile, [g](std::size_t cell) { return cell == g; }))
      out[t] = polyline(map, from, path_to(g, search.parent, w), to[t]);
  }
  return out;
}

Approach RoutePlanner::approach(Point2 from, Point2 target, double within, const std::set<std::string>& closed) const {
  Approach out;
  out.closest = from;
  out.closest_m = dist(from, target);
  if (out.closest_m <= within + 1e-9) {
    out.route = Route{{from}, 0.0};
    return out;
  }
  const Impl& inflated = impl();
  const OccupancyGrid& map = inflated.world->map;
  const int w = inflated.width, h = inflated.height;
  const std::vector<std::uint8_t> blocked = blocked_grid(closed);
  auto index = [w](int c, int r) { return static_cast<std::size_t>(r) * w + c; };
  auto start = cell_at(map, from);
  if (start && !inflated.base.empty() && !blocked[index(start->col, start->row)]) {
    // Towards the disc of radius `within` round the target: the distance to the disc is
    // admissible and consistent (it shrinks by at most the length of a step).
    const double res = map.resolution_m;
    auto centre_of = [&](std::size_t i) { return cell_centre(map, Cell{static_cast<int>(i % w), static_cast<int>(i / w)}); };
    auto to_disc = [&](std::size_t i) { return std::max(0.0, dist(centre_of(i), target) - within) / res; };
    auto in_disc = [&](std::size_t i) {
      Point2 centre = centre_of(i);
      double d = dist(centre, target);
      if (d <= within + 1e-9) return true;  // a cell exactly that far counts, whatever the rounding
      if (d < out.closest_m) out.closest = centre, out.closest_m = d;
      return false;
    };
    GridSearch search;
    if (auto arrived = grid_astar(blocked, w, h, index(start->col, start->row), search, to_disc, in_disc)) {
      out.route = polyline(map, from, path_to(*arrived, search.parent, w), centre_of(*arrived));
      return out;
    }
  }
  // No way into the disc: what stands between the nearest place and the target, first.
  const World& world = *inflated.world;
  double step = map.resolution_m / 2;
  for (double t = 0; t <= out.closest_m; t += step) {
    Point2 p{out.closest.x + (target.x - out.closest.x) * t / out.closest_m,
             out.closest.y + (target.y - out.closest.y) * t / out.closest_m};
    auto cell = cell_at(map, p);
    if (!cell || inflated.base.empty()) {
      out.blocker = Approach::Blocker::Outside;
      return out;
    }
    std::size_t i = index(cell->col, cell->row);
    if (inflated.base[i] == kObstacle) {
      out.blocker = Approach::Blocker::Obstacle;
      return out;
    }
    if (inflated.forbidden_zone[i] >= 0) {
      out.blocker = Approach::Blocker::Forbidden;
      out.blocker_name = world.forbidden[inflated.forbidden_zone[i]].name;
      return out;
    }
    for (std::size_t d = 0; d < world.doors.size(); ++d)
      if (closed.count(world.doors[d].name) &&
          std::binary_search(inflated.door_cells[d].begin(), inflated.door_cells[d].end(), i)) {
        out.blocker = Approach::Blocker::Door;
        out.blocker_name = world.doors[d].name;
        return out;
      }
  }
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
