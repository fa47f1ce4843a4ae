// The drawing of the world: an item is drawn where it lies (its `at`, else its approach pose),
// not at its scene's square; the book of the SAM apartment lies deep on the shelf.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "world/occupancy_map.hpp"
#include "world/render.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

// Whether the SVG has a circle of the items' colour within half a pixel of `at` (pixels).
bool item_circle_at(const std::string& svg, Point2 at) {
  static const std::regex circle(R"re(<circle cx="([-0-9.e]+)" cy="([-0-9.e]+)" r="[-0-9.e]+" fill="#7828a0"/>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator(); ++it)
    if (std::abs(std::stod((*it)[1]) - at.x) < 0.5 && std::abs(std::stod((*it)[2]) - at.y) < 0.5) return true;
  return false;
}

TEST(Render, ItemsAreDrawnWhereTheyLie) {
  World w = load_world(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/world.yaml");
  RenderOptions options;
  std::string svg = render_svg(w, options);
  for (const char* name : {"book", "migralgine", "glass"}) {
    const Item* item = w.item(name);
    ASSERT_NE(item, nullptr) << name;
    auto lies = item_point(w, *item);
    ASSERT_TRUE(lies) << name;
    Point2 g = to_grid(w.map, *lies);
    double cell = std::max(1, options.pixels_per_cell);
    EXPECT_TRUE(item_circle_at(svg, {g.x * cell, g.y * cell})) << name;
  }
  // The book's `at` is 0.95 m ahead of pt6, beyond where its approach pose (0.50 m) would put it.
  const Item* book = w.item("book");
  const Waypoint* pt = w.waypoint(book->waypoint);
  auto lies = item_point(w, *book);
  EXPECT_NEAR(std::hypot(lies->x - pt->pose.at.x, lies->y - pt->pose.at.y), 0.95, 1e-9);
}

}  // namespace
}  // namespace midas::world
