#pragma once
// The metric map in the ROS map_server convention: a YAML file (image, resolution, origin,
// negate, occupied_thresh, free_thresh, mode) naming a PGM occupancy image, so that a map made
// with ROS tools (map_saver, a drawing program) drops in. See docs/world.md.
//
// Cells are addressed (col, row) with row 0 the top row of the image, as in the PGM; the map
// frame has the origin at the lower-left corner of the lower-left cell, rotated by origin.theta.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/world_model.hpp"

namespace midas::world {

// Reads the map YAML at `path` and the PGM it names (relative to the YAML's directory unless
// absolute). Throws InputError: YAML problems with file:line:col, PGM problems naming the file.
OccupancyGrid load_occupancy_map(const std::string& path);

// The same from texts in memory (the fuzz target and tests): `yaml_file` names the YAML for
// messages; the PGM bytes are given, `pgm_file` names them.
OccupancyGrid read_occupancy_map(std::string_view yaml_text, const std::string& yaml_file,
                                 std::string_view pgm_bytes, const std::string& pgm_file);

// A decoded PGM image (P5 binary or P2 ASCII): grey values as read, 0..maxval.
struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<int> pixels;  // row-major from the top
};
PgmImage read_pgm(std::string_view bytes, const std::string& file);

// The thresholds of map_server's trinary mode: a pixel's occupancy is p = (maxval - v) / maxval
// (or v / maxval with negate); occupied when p > occupied_thresh, free when p < free_thresh,
// unknown otherwise. The base treats anything not free as blocked.
struct MapThresholds {
  bool negate = false;
  double occupied = 0.65;
  double free = 0.196;
};
std::vector<std::uint8_t> blocked_cells(const PgmImage& image, const MapThresholds& t);

// Grid geometry shared by the route planner, the loader's checks and the renderer.
struct Cell {
  int col = 0;
  int row = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};
// The cell a map-frame point falls in; nullopt outside the grid.
std::optional<Cell> cell_at(const OccupancyGrid& map, Point2 p);
// Continuous cell coordinates of a point (col + fraction, row + fraction from the top).
Point2 to_grid(const OccupancyGrid& map, Point2 p);
// The map-frame centre of a cell.
Point2 cell_centre(const OccupancyGrid& map, Cell c);
// Indices (row * width + col) of the cells whose centre lies inside the polygon (even-odd rule).
std::vector<std::size_t> cells_inside(const OccupancyGrid& map, const Polygon& area);
// Even-odd point-in-polygon test in the map frame.
bool inside(const Polygon& area, Point2 p);

}  // namespace midas::world
