#include "robot/sim_world.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

namespace midas::robot {
namespace {

template <class T>
const T* find_named(const std::vector<T>& v, std::string_view name) {
  for (const T& x : v)
    if (x.name == name) return &x;
  return nullptr;
}

}  // namespace

SimWorld::SimWorld(const world::World& w) : world_(&w) {
  using K = KnownArmPose::Kind;
  for (const world::NamedArmPose& p : w.robot.arm.poses) poses_.push_back({K::Named, p.name, p.pose});
  for (const world::Scene& s : w.scenes) poses_.push_back({K::SceneApproach, s.name, s.approach});
  for (const world::Item& i : w.items) poses_.push_back({K::ItemApproach, i.name, i.approach});
  RobotState start = initial_state(w);
  items_ = start.items;  // assign() takes only the items and doors it knows
  doors_ = start.doors;
  assign(start);
  for (const auto& [door, open] : doors_)
    if (!open) doors_believed_closed.insert(door);
}

RobotState SimWorld::state() const {
  RobotState s;
  s.pose = robot_pose;
  s.waypoint = robot_waypoint;
  s.nearest_waypoint = nearest_waypoint();
  s.distance_driven_m = distance_driven_m;
  s.arm_position = arm_position;
  s.arm_rotation = arm_rotation;
  s.arm_xyz = arm_xyz;
  s.between_jaws = between_jaws;
  s.gripper_open = gripper_open;
  s.held = held;
  s.items.insert(items_.begin(), items_.end());
  s.doors.insert(doors_.begin(), doors_.end());
  s.revision = revision_;
  return s;
}

void SimWorld::assign(const RobotState& s) {
  robot_pose = s.pose;
  robot_waypoint = s.waypoint;
  distance_driven_m = s.distance_driven_m;
  arm_position = s.arm_position;
  arm_rotation = s.arm_rotation;
  arm_xyz = s.arm_xyz;
  between_jaws = s.between_jaws;
  gripper_open = s.gripper_open;
  held = s.held;
  for (const auto& [name, item] : s.items)
    if (ItemState* mine = this->item(name)) *mine = item;
  for (const auto& [door, open] : s.doors)
    if (doors_.count(door) && door_open(door) != open) set_door(door, open);
  touch();
}

const world::Waypoint* SimWorld::waypoint(std::string_view name) const { return find_named(world_->waypoints, name); }
const world::Scene* SimWorld::scene(std::string_view name) const { return find_named(world_->scenes, name); }
const world::Door* SimWorld::door(std::string_view name) const { return find_named(world_->doors, name); }

std::vector<const KnownArmPose*> SimWorld::arm_poses(std::string_view position, std::string_view rotation) const {
  std::vector<const KnownArmPose*> out;
  for (const KnownArmPose& p : poses_)
    if (p.pose.position == position && p.pose.rotation == rotation) out.push_back(&p);
  return out;
}

std::string SimWorld::nearest_waypoint() const {
  if (!robot_waypoint.empty()) return robot_waypoint;
  std::string best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const world::Waypoint& w : world_->waypoints) {
    double d = std::hypot(w.pose.at.x - robot_pose.at.x, w.pose.at.y - robot_pose.at.y);
    if (d < best_d) {
      best_d = d;
      best = w.name;
    }
  }
  return best;
}

const ItemState* SimWorld::item(std::string_view name) const {
  auto it = items_.find(name);
  return it == items_.end() ? nullptr : &it->second;
}
ItemState* SimWorld::item(std::string_view name) {
  auto it = items_.find(name);
  return it == items_.end() ? nullptr : &it->second;
}

std::string SimWorld::where(std::string_view name) const {
  const ItemState* s = item(name);
  if (!s) return "unknown item";
  std::string text;
  switch (s->place) {
    case ItemPlace::Scene: text = "in the " + s->scene + " (at " + s->waypoint + ")"; break;
    case ItemPlace::Waypoint: text = "at " + s->waypoint; break;
    case ItemPlace::Held: text = "in the gripper"; break;
    case ItemPlace::Person: text = "with the person"; break;
  }
  if (s->missing) text += " (missing)";
  return text;
}

// Where an item put down at a waypoint lies when nobody says: where its approach pose reaches
// from there.
std::optional<world::Point2> default_point(const world::World& w, std::string_view item, std::string_view waypoint) {
  const world::Item* model = w.item(item);
  const world::Waypoint* wp = w.waypoint(waypoint);
  if (!model || !wp) return std::nullopt;
  return world::map_point(wp->pose, model->approach.xyz);
}

void SimWorld::put_in_scene(std::string_view name, std::string_view scene_name, std::optional<world::Point2> at) {
  ItemState* s = item(name);
  const world::Scene* sc = scene(scene_name);
  if (!s || !sc) return;
  s->place = ItemPlace::Scene;
  s->scene = sc->name;
  s->waypoint = sc->waypoint;
  s->at = at ? at : default_point(*world_, name, sc->waypoint);
  if (held == name) held.clear();
  touch();
}

void SimWorld::put_at_waypoint(std::string_view name, std::string_view waypoint_name, std::optional<world::Point2> at) {
  ItemState* s = item(name);
  if (!s) return;
  s->place = ItemPlace::Waypoint;
  s->scene.clear();
  s->waypoint = std::string(waypoint_name);
  s->at = at ? at : default_point(*world_, name, waypoint_name);
  if (held == name) held.clear();
  touch();
}

std::optional<double> SimWorld::item_distance(std::string_view name) const {
  const ItemState* s = item(name);
  if (!s || !s->at) return std::nullopt;
  return std::hypot(s->at->x - robot_pose.at.x, s->at->y - robot_pose.at.y);
}

std::optional<std::string> SimWorld::beyond_reach(std::string_view name) const {
  std::optional<double> d = item_distance(name);
  double reach = world_->robot.arm.reach_m;
  if (!d || *d <= reach + 1e-9) return std::nullopt;
  char buf[160];
  std::snprintf(buf, sizeof buf, "the %.*s is out of the arm's reach: it lies %.2f m from the base, the arm reaches %.2f m",
                static_cast<int>(name.size()), name.data(), *d, reach);
  return std::string(buf);
}

void SimWorld::give_to_person(std::string_view name) {
  ItemState* s = item(name);
  if (!s) return;
  s->place = ItemPlace::Person;
  s->scene.clear();
  s->waypoint.clear();
  s->at.reset();
  if (held == name) held.clear();
  touch();
}

void SimWorld::grip(std::string_view name) {
  ItemState* s = item(name);
  if (!s) return;
  s->place = ItemPlace::Held;
  s->scene.clear();
  s->waypoint.clear();
  s->at.reset();
  held = std::string(name);
  if (between_jaws == name) between_jaws.clear();
  touch();
}

bool SimWorld::door_open(std::string_view name) const {
  auto it = doors_.find(name);
  return it == doors_.end() || it->second;
}

void SimWorld::set_door(std::string_view name, bool open) {
  auto it = doors_.find(name);
  if (it == doors_.end() || it->second == open) return;
  it->second = open;
  ++doors_version_;
  touch();
}

std::set<std::string> SimWorld::closed_doors() const {
  std::set<std::string> out;
  for (const auto& [name, open] : doors_)
    if (!open) out.insert(name);
  return out;
}

}  // namespace midas::robot
