#include "world/world_model.hpp"

#include <algorithm>
#include <cmath>

namespace midas::world {
namespace {

template <class T>
const T* find_named(const std::vector<T>& items, std::string_view name) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& x) { return x.name == name; });
  return it == items.end() ? nullptr : &*it;
}

}  // namespace

Point2 Door::centre() const {
  Point2 c;
  if (area.vertices.empty()) return c;
  for (const Point2& v : area.vertices) c.x += v.x, c.y += v.y;
  c.x /= static_cast<double>(area.vertices.size());
  c.y /= static_cast<double>(area.vertices.size());
  return c;
}

const Waypoint* World::waypoint(std::string_view name) const { return find_named(waypoints, name); }
const Door* World::door(std::string_view name) const { return find_named(doors, name); }
const Scene* World::scene(std::string_view name) const { return find_named(scenes, name); }
const Item* World::item(std::string_view name) const { return find_named(items, name); }
const Room* World::room(std::string_view name) const { return find_named(rooms, name); }

Point2 map_point(const Pose2& base, const Point3& p) {
  double c = std::cos(base.theta), s = std::sin(base.theta);
  return {base.at.x + c * p.x - s * p.y, base.at.y + s * p.x + c * p.y};
}

std::optional<Point2> item_point(const World& world, const Item& item) {
  const Waypoint* wp = world.waypoint(item.waypoint);
  if (!wp) return std::nullopt;
  return map_point(wp->pose, item.at.value_or(item.approach.xyz));
}

}  // namespace midas::world
