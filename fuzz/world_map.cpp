// Fuzzes the map_server reader: the input is a PGM image, optionally preceded by a map YAML and
// a line "@@@". Any input must either load or raise InputError; loaded maps are inflated and
// searched once so that the route planner sees odd grids too.
#include <cstdint>
#include <string>

#include "world/occupancy_map.hpp"
#include "world/route.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string yaml = "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n";
  std::size_t split = text.find("\n@@@\n");
  if (split != std::string::npos) {
    yaml = text.substr(0, split);
    text = text.substr(split + 5);
  }
  try {
    midas::world::World w;
    w.map = midas::world::read_occupancy_map(yaml, "map.yaml", text, "map.pgm");
    if (static_cast<long long>(w.map.width) * w.map.height > 1'000'000) return 0;  // keep runs short
    w.robot.radius_m = 0.15;
    midas::world::RoutePlanner planner(w);
    midas::world::Point2 a = midas::world::cell_centre(w.map, {0, 0});
    midas::world::Point2 b = midas::world::cell_centre(w.map, {w.map.width - 1, w.map.height - 1});
    planner.route(a, b, {});
  } catch (const midas::InputError&) {
  }
  return 0;
}
