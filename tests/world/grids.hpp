#pragma once
// Small worlds drawn as text for the route and extraction tests: '#' is an occupied cell, any
// other character a free one; the first string is the top row. Cells are 0.1 m, the origin is
// the lower-left corner, and the robot is a point unless a test gives it a radius.
#include <string>
#include <vector>

#include "world/occupancy_map.hpp"
#include "world/world_model.hpp"

namespace midas::world::testing {

inline World world_from_art(const std::vector<std::string>& rows, double radius_m = 0) {
  World w;
  w.file = "art.yaml";
  w.map.resolution_m = 0.1;
  w.map.height = static_cast<int>(rows.size());
  w.map.width = static_cast<int>(rows.front().size());
  for (const std::string& row : rows)
    for (char c : row) w.map.occupied.push_back(c == '#' ? 1 : 0);
  w.robot.radius_m = radius_m;
  return w;
}

// The map-frame centre of cell (col, row), row 0 at the top.
inline Point2 at(const World& w, int col, int row) { return cell_centre(w.map, Cell{col, row}); }

// An axis-aligned rectangle covering cells col0..col1, row0..row1 (inclusive).
inline Polygon cells_box(const World& w, int col0, int row0, int col1, int row1) {
  double r = w.map.resolution_m;
  double x0 = col0 * r, x1 = (col1 + 1) * r;
  double y1 = (w.map.height - row0) * r, y0 = (w.map.height - row1 - 1) * r;
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

}  // namespace midas::world::testing
