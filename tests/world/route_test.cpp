// The base's route planner: shortest routes on the 8-connected grid around obstacles, inflated
// by the robot's radius, kept out of forbidden zones and stopped by closed doors.
#include <gtest/gtest.h>

#include <cmath>

#include "grids.hpp"
#include "world/route.hpp"

namespace midas::world {
namespace {

using testing::at;
using testing::cells_box;
using testing::world_from_art;

// Every point along the polyline (sampled finely) lies on a free cell of `blocked`.
void expect_clear(const World& w, const Route& r, const std::vector<std::uint8_t>& blocked) {
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    Point2 a = r.points[i - 1], b = r.points[i];
    for (int k = 0; k <= 50; ++k) {
      Point2 p{a.x + (b.x - a.x) * k / 50.0, a.y + (b.y - a.y) * k / 50.0};
      auto c = cell_at(w.map, p);
      ASSERT_TRUE(c.has_value());
      EXPECT_EQ(blocked[static_cast<std::size_t>(c->row) * w.map.width + c->col], 0)
          << "route crosses cell " << c->col << "," << c->row;
    }
  }
}

TEST(Route, StraightAcrossAnEmptyRoom) {
  World w = world_from_art({"..........", "..........", ".........."});
  RoutePlanner planner(w);
  auto r = planner.route(at(w, 0, 1), at(w, 9, 1), {});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->points.size(), 2u);  // collinear cells dropped
  EXPECT_EQ(r->points.front(), at(w, 0, 1));
  EXPECT_EQ(r->points.back(), at(w, 9, 1));
  EXPECT_NEAR(r->length_m, 0.9, 1e-9);
}

TEST(Route, OctileLengthOnTheDiagonal) {
  World w = world_from_art({"......", "......", "......", "......"});
  RoutePlanner planner(w);
  auto r = planner.route(at(w, 0, 3), at(w, 5, 1), {});
  ASSERT_TRUE(r);
  // Two diagonal steps and three straight ones: the shortest 8-connected path.
  EXPECT_NEAR(r->length_m, 0.1 * (3 + 2 * std::sqrt(2.0)), 1e-9);
}

TEST(Route, GoesAroundAWall) {
  World w = world_from_art({
      "..........",
      "....#.....",
      "....#.....",
      "....#.....",
      "....#.....",
  });
  RoutePlanner planner(w);
  auto r = planner.route(at(w, 2, 4), at(w, 7, 4), {});
  ASSERT_TRUE(r);
  EXPECT_GT(r->length_m, 0.5 + 0.5);  // up over the wall's top and back down
  expect_clear(w, *r, planner.blocked_grid({}));
  // The route passes through the only gap, above the wall.
  bool over = false;
  for (Point2 p : r->points) over = over || p.y > 0.4;
  EXPECT_TRUE(over);
}

TEST(Route, NeverCutsACorner) {
  // Two obstacles touching at a corner leave a diagonal "gap" the base cannot squeeze through.
  World w = world_from_art({
      "...#",
      "..#.",
  });
  RoutePlanner planner(w);
  EXPECT_FALSE(planner.route(at(w, 3, 1), at(w, 0, 0), {}));
}

TEST(Route, InflationClosesANarrowGap) {
  std::vector<std::string> art = {
      "#########",
      "....#....",
      "....#....",
      ".........",  // a gap one cell wide
      "....#....",
      "....#....",
      "#########",
  };
  World point = world_from_art(art, 0.0);
  EXPECT_TRUE(RoutePlanner(point).route(at(point, 1, 3), at(point, 7, 3), {}));
  // With a radius of one cell the wall's cells beside the gap grow into it.
  World fat = world_from_art(art, 0.1);
  RoutePlanner planner(fat);
  EXPECT_FALSE(planner.route(at(fat, 1, 3), at(fat, 7, 3), {}));
  EXPECT_EQ(planner.why_blocked(at(fat, 4, 3), {}), "in an obstacle (inflated by the robot's radius)");
  EXPECT_EQ(planner.why_blocked(at(fat, 1, 3), {}), "");
}

TEST(Route, ClosedDoorBlocksTheOnlyWay) {
  World w = world_from_art({
      "....#....",
      "....#....",
      ".........",
      "....#....",
  });
  w.doors.push_back(Door{"hall-door", cells_box(w, 4, 2, 4, 2), false, {}, {}});
  RoutePlanner planner(w);
  EXPECT_EQ(planner.closed_doors(), std::set<std::string>{"hall-door"});
  // route() takes the closed doors from its caller, not from the world file.
  EXPECT_TRUE(planner.route(at(w, 0, 2), at(w, 8, 2), {}));
  EXPECT_FALSE(planner.route(at(w, 0, 2), at(w, 8, 2), {"hall-door"}));
  EXPECT_EQ(planner.why_blocked(at(w, 4, 2), {"hall-door"}), "in closed door 'hall-door'");
  EXPECT_TRUE(planner.route(at(w, 0, 2), at(w, 8, 2), {"no-such-door"}));
}

TEST(Route, ClosedDoorLeavesALongerDetour) {
  World w = world_from_art({
      "....#....",
      ".........",  // the far way round
      "....#....",
      "....#....",
      ".........",  // the door
      "....#....",
  });
  w.doors.push_back(Door{"near", cells_box(w, 4, 4, 4, 4), true, {}, {}});
  RoutePlanner planner(w);
  auto open = planner.route(at(w, 0, 4), at(w, 8, 4), {});
  auto shut = planner.route(at(w, 0, 4), at(w, 8, 4), {"near"});
  ASSERT_TRUE(open && shut);
  EXPECT_NEAR(open->length_m, 0.8, 1e-9);
  // Up to the gap at the top and down again: two legs of 3 diagonal and 1 straight step.
  EXPECT_NEAR(shut->length_m, 0.2 * (4 + 3 * (std::sqrt(2.0) - 1)), 1e-9);
  expect_clear(w, *shut, planner.blocked_grid({"near"}));
}

TEST(Route, KeepsOutOfForbiddenZones) {
  World w = world_from_art({
      "..........",
      "..........",
      "..........",
  });
  w.forbidden.push_back(ForbiddenZone{"rug", cells_box(w, 4, 1, 5, 2), {}});
  RoutePlanner planner(w);
  auto r = planner.route(at(w, 1, 2), at(w, 8, 2), {});
  ASSERT_TRUE(r);
  EXPECT_GT(r->length_m, 0.7 + 1e-6);
  expect_clear(w, *r, planner.blocked_grid({}));
  EXPECT_EQ(planner.why_blocked(at(w, 4, 2), {}), "in forbidden zone 'rug'");
  // A zone across the whole room cuts it in two.
  w.forbidden.push_back(ForbiddenZone{"stairs", cells_box(w, 6, 0, 6, 2), {}});
  RoutePlanner cut(w);
  EXPECT_FALSE(cut.route(at(w, 1, 2), at(w, 8, 2), {}));
}

TEST(Route, EndsOutsideTheMapOrOnBlockedCells) {
  World w = world_from_art({"....", ".#..", "...."});
  RoutePlanner planner(w);
  EXPECT_FALSE(planner.route(Point2{-1, 0.1}, at(w, 3, 0), {}));
  EXPECT_FALSE(planner.route(at(w, 0, 0), Point2{0.2, 5}, {}));
  EXPECT_FALSE(planner.route(at(w, 1, 1), at(w, 3, 0), {}));
  EXPECT_EQ(planner.why_blocked(Point2{9, 9}, {}), "outside the map");
  auto same = planner.route(at(w, 0, 0), at(w, 0, 0), {});
  ASSERT_TRUE(same);
  EXPECT_EQ(same->length_m, 0);
}

// Reachability by plain flood fill over blocked_grid with A*'s moves (8 neighbours, no corner
// cutting): what route() must agree with, whatever shortcuts it takes.
bool flood_reaches(const World& w, const std::vector<std::uint8_t>& blocked, Cell from, Cell to) {
  int width = w.map.width, height = w.map.height;
  auto idx = [&](int c, int r) { return static_cast<std::size_t>(r) * width + c; };
  std::vector<char> seen(blocked.size(), 0);
  std::vector<Cell> todo{from};
  seen[idx(from.col, from.row)] = 1;
  while (!todo.empty()) {
    Cell c = todo.back();
    todo.pop_back();
    if (c == to) return true;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        int nc = c.col + dc, nr = c.row + dr;
        if (nc < 0 || nr < 0 || nc >= width || nr >= height || blocked[idx(nc, nr)] || seen[idx(nc, nr)]) continue;
        if (dc && dr && (blocked[idx(nc, c.row)] || blocked[idx(c.col, nr)])) continue;
        seen[idx(nc, nr)] = 1;
        todo.push_back(Cell{nc, nr});
      }
  }
  return false;
}

TEST(Route, AgreesWithAFloodFillOnRandomGridsWithDoors) {
  // Random walls, with doors (some overlapping, some over walls) opened and closed at random:
  // the planner's quick "apart" answer must never hide a route.
  std::uint32_t seed = 12345;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  int routes = 0, none = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::string> art(12, std::string(16, '.'));
    for (auto& row : art)
      for (char& c : row)
        if (next(100) < 35) c = '#';
    World w = world_from_art(art);
    for (int d = 0; d < 5; ++d) {
      int c = static_cast<int>(next(14)), r = static_cast<int>(next(10));
      w.doors.push_back(Door{"d" + std::to_string(d), cells_box(w, c, r, c + static_cast<int>(next(3)), r + static_cast<int>(next(3))),
                             true, {}, {}});
    }
    RoutePlanner planner(w);
    for (int q = 0; q < 30; ++q) {
      std::set<std::string> closed;
      for (int d = 0; d < 5; ++d)
        if (next(2)) closed.insert("d" + std::to_string(d));
      Cell a{static_cast<int>(next(16)), static_cast<int>(next(12))}, b{static_cast<int>(next(16)), static_cast<int>(next(12))};
      std::vector<std::uint8_t> blocked = planner.blocked_grid(closed);
      bool ends_free = !blocked[static_cast<std::size_t>(a.row) * 16 + a.col] && !blocked[static_cast<std::size_t>(b.row) * 16 + b.col];
      bool expected = ends_free && flood_reaches(w, blocked, a, b);
      auto r = planner.route(at(w, a.col, a.row), at(w, b.col, b.row), closed);
      EXPECT_EQ(r.has_value(), expected) << "trial " << trial << " query " << q;
      if (r) expect_clear(w, *r, blocked);
      (expected ? routes : none)++;
    }
  }
  EXPECT_GT(routes, 100);  // both answers are well represented
  EXPECT_GT(none, 100);
}

TEST(Route, InflationMatchesTheDefinitionOnRandomGrids) {
  // A cell is blocked when an occupied cell's centre lies within the radius of its centre.
  std::uint32_t seed = 99;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  for (double radius : {0.0, 0.05, 0.1, 0.15, 0.25, 0.33, 0.7, 5.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<std::string> art(9 + next(6), std::string(7 + next(9), '.'));
      int density = static_cast<int>(next(12));
      for (auto& row : art)
        for (char& c : row)
          if (static_cast<int>(next(100)) < density) c = '#';
      World w = world_from_art(art, radius);
      std::vector<std::uint8_t> got = RoutePlanner(w).blocked_grid({});
      double rc = radius / w.map.resolution_m;
      int width = w.map.width, height = w.map.height;
      for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
          bool near = false;
          for (int r2 = 0; r2 < height && !near; ++r2)
            for (int c2 = 0; c2 < width && !near; ++c2)
              near = art[r2][c2] == '#' && double(r - r2) * (r - r2) + double(c - c2) * (c - c2) <= rc * rc;
          EXPECT_EQ(got[static_cast<std::size_t>(r) * width + c], near ? 1 : 0)
              << "radius " << radius << " trial " << trial << " cell " << c << "," << r;
        }
    }
  }
}

TEST(Route, OnePointsCheckSaysWhatThePlannersGridSays) {
  // why_blocked(world, p) looks only at the cells near p; on random grids with radii, zones and
  // doors (open and closed, overlapping) it must agree with the planner's inflated grid everywhere,
  // outside the map included.
  std::uint32_t seed = 4242;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  int blocked = 0, free = 0;
  for (double radius : {0.0, 0.07, 0.1, 0.16, 0.3}) {
    for (int trial = 0; trial < 8; ++trial) {
      std::vector<std::string> art(8 + next(5), std::string(8 + next(7), '.'));
      for (auto& row : art)
        for (char& c : row)
          if (next(100) < 6) c = '#';
      World w = world_from_art(art, radius);
      int width = w.map.width, height = w.map.height;
      auto box = [&] {
        int c = static_cast<int>(next(width - 2)), r = static_cast<int>(next(height - 2));
        return cells_box(w, c, r, c + static_cast<int>(next(3)), r + static_cast<int>(next(3)));
      };
      w.forbidden.push_back(ForbiddenZone{"rug", box(), {}});
      for (int d = 0; d < 3; ++d) w.doors.push_back(Door{"d" + std::to_string(d), box(), true, {}, {}});
      RoutePlanner planner(w);
      for (int q = 0; q < 4; ++q) {
        std::set<std::string> closed;
        for (int d = 0; d < 3; ++d)
          if (next(2)) closed.insert("d" + std::to_string(d));
        for (int r = -1; r <= height; ++r)
          for (int c = -1; c <= width; ++c) {
            Point2 p = at(w, c, r);
            std::string want = planner.why_blocked(p, closed);
            EXPECT_EQ(why_blocked(w, p, closed), want) << "radius " << radius << " trial " << trial << " cell " << c << "," << r;
            (want.empty() ? free : blocked)++;
          }
      }
    }
  }
  EXPECT_GT(blocked, 500);  // both answers are well represented
  EXPECT_GT(free, 500);
}

TEST(Route, ABatchOfRoutesIsEachRouteAlone) {
  // routes() shares its buffers between the searches: every answer must be route()'s, also after
  // a goal with no route or on a blocked cell.
  std::uint32_t seed = 777;
  auto next = [&seed](std::uint32_t n) {
    seed = seed * 1664525u + 1013904223u;
    return (seed >> 8) % n;
  };
  int found = 0, none = 0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<std::string> art(14, std::string(18, '.'));
    for (auto& row : art)
      for (char& c : row)
        if (next(100) < 28) c = '#';
    World w = world_from_art(art);
    w.doors.push_back(Door{"d", cells_box(w, 6, 4, 8, 6), true, {}, {}});
    RoutePlanner planner(w);
    std::set<std::string> closed;
    if (trial % 2) closed.insert("d");
    Point2 from = at(w, static_cast<int>(next(18)), static_cast<int>(next(14)));
    std::vector<Point2> to;
    for (int k = 0; k < 12; ++k) to.push_back(at(w, static_cast<int>(next(18)), static_cast<int>(next(14))));
    std::vector<std::optional<Route>> batch = planner.routes(from, to, closed);
    ASSERT_EQ(batch.size(), to.size());
    for (std::size_t k = 0; k < to.size(); ++k) {
      std::optional<Route> alone = planner.route(from, to[k], closed);
      ASSERT_EQ(batch[k].has_value(), alone.has_value()) << "trial " << trial << " goal " << k;
      if (!alone) {
        ++none;
        continue;
      }
      ++found;
      EXPECT_EQ(batch[k]->points, alone->points) << "trial " << trial << " goal " << k;
      EXPECT_EQ(batch[k]->length_m, alone->length_m);
    }
  }
  EXPECT_GT(found, 20);
  EXPECT_GT(none, 20);
}

TEST(Route, DistanceToPolyline) {
  std::vector<Point2> line = {{0, 0}, {2, 0}, {2, 2}};
  EXPECT_NEAR(distance_to_polyline({1, 1}, line), 1, 1e-12);
  EXPECT_NEAR(distance_to_polyline({3, 1}, line), 1, 1e-12);
  EXPECT_NEAR(distance_to_polyline({-1, 0}, line), 1, 1e-12);
  EXPECT_NEAR(distance_to_polyline({2, 3}, line), 1, 1e-12);
}

// --- Approaches: moving closer to a point until it lies within a distance.

double to(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Approach, StopsAtTheFirstPlaceWithinTheDistance) {
  World w = world_from_art({"..........", "..........", ".........."});
  RoutePlanner planner(w);
  Approach a = planner.approach(at(w, 0, 1), at(w, 9, 1), 0.3, {});
  ASSERT_TRUE(a.route);
  EXPECT_EQ(a.route->points.front(), at(w, 0, 1));
  EXPECT_LE(to(a.route->points.back(), at(w, 9, 1)), 0.3 + 1e-9);
  EXPECT_NEAR(a.route->length_m, 0.6, 1e-9);  // 0.9 m away, 0.3 m is close enough
  // Already close enough: a route of one point, 0 m.
  Approach here = planner.approach(at(w, 7, 1), at(w, 9, 1), 0.3, {});
  ASSERT_TRUE(here.route);
  EXPECT_EQ(here.route->points.size(), 1u);
  EXPECT_EQ(here.route->length_m, 0.0);
}

TEST(Approach, TheTargetMayLieOnAnObstacle) {
  // A shelf along the top: the target lies on it; the base stops in front of it.
  World w = world_from_art({
      "##########",
      "..........",
      "..........",
      "..........",
      "..........",
  });
  RoutePlanner planner(w);
  Point2 book = at(w, 5, 0);
  Approach a = planner.approach(at(w, 5, 4), book, 0.25, {});
  ASSERT_TRUE(a.route);
  EXPECT_NEAR(a.route->length_m, 0.2, 1e-9);  // from 0.4 m to 0.2 m away, straight ahead
  EXPECT_LE(to(a.route->points.back(), book), 0.25);
}

TEST(Approach, TakesTheShortestDriveNotTheNearestPlace) {
  // The target is behind a wall: the nearer side of the wall is close enough; no detour.
  World w = world_from_art({
      "..........",
      "....#.....",
      "....#.....",
      "....#.....",
      "..........",
  });
  RoutePlanner planner(w);
  Point2 target = at(w, 5, 2);
  Approach a = planner.approach(at(w, 0, 2), target, 0.25, {});
  ASSERT_TRUE(a.route);
  EXPECT_NEAR(a.route->length_m, 0.3, 1e-9);  // to col 3, 0.2 m from the target through the wall
  expect_clear(w, *a.route, planner.blocked_grid({}));
}

TEST(Approach, SaysHowCloseItGetsAndWhatStandsInTheWay) {
  // A deep shelf: the target lies 0.4 m inside it, the base is a point, the disc is 0.2 m.
  World w = world_from_art({
      "##########",
      "##########",
      "##########",
      "##########",
      "..........",
      "..........",
  });
  RoutePlanner planner(w);
  Point2 target = at(w, 5, 0);
  Approach a = planner.approach(at(w, 5, 5), target, 0.2, {});
  EXPECT_FALSE(a.route);
  EXPECT_EQ(a.closest, at(w, 5, 4));
  EXPECT_NEAR(a.closest_m, 0.4, 1e-9);
  EXPECT_EQ(a.blocker, Approach::Blocker::Obstacle);
  // A forbidden zone in front of it, and a closed door.
  World z = world_from_art({"..........", "..........", "..........", ".........."});
  z.forbidden.push_back(ForbiddenZone{"rug", cells_box(z, 0, 1, 9, 1), {}});
  RoutePlanner zp(z);
  Approach f = zp.approach(at(z, 5, 3), at(z, 5, 0), 0.15, {});
  EXPECT_FALSE(f.route);
  EXPECT_EQ(f.closest, at(z, 5, 2));
  EXPECT_EQ(f.blocker, Approach::Blocker::Forbidden);
  EXPECT_EQ(f.blocker_name, "rug");
  World d = world_from_art({"..........", "..........", "..........", ".........."});
  d.doors.push_back(Door{"pantry", cells_box(d, 0, 1, 9, 1), true, {}, {}});
  RoutePlanner dp(d);
  Approach shut = dp.approach(at(d, 5, 3), at(d, 5, 0), 0.15, {"pantry"});
  EXPECT_FALSE(shut.route);
  EXPECT_EQ(shut.blocker, Approach::Blocker::Door);
  EXPECT_EQ(shut.blocker_name, "pantry");
  Approach open = dp.approach(at(d, 5, 3), at(d, 5, 0), 0.15, {});
  ASSERT_TRUE(open.route);
  EXPECT_NEAR(open.route->length_m, 0.2, 1e-9);
}

TEST(Approach, FromABlockedPlaceThereIsNoRoute) {
  World w = world_from_art({"..........", "....#.....", ".........."});
  RoutePlanner planner(w);
  Approach a = planner.approach(at(w, 4, 1), at(w, 9, 1), 0.2, {});
  EXPECT_FALSE(a.route);
  EXPECT_EQ(a.closest, at(w, 4, 1));
  EXPECT_EQ(a.blocker, Approach::Blocker::Obstacle);
  Approach out = planner.approach({-5, -5}, at(w, 9, 1), 0.2, {});
  EXPECT_FALSE(out.route);
  EXPECT_EQ(out.blocker, Approach::Blocker::Outside);
}

}  // namespace
}  // namespace midas::world
