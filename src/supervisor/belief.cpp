#include "supervisor/belief.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/robot_state.hpp"

namespace midas::supervisor {
namespace {

// Where along a polyline the point `p` lies (the distance from its start to the nearest point).
double along(const std::vector<world::Point2>& line, world::Point2 p) {
  double best = std::numeric_limits<double>::infinity(), at = 0, walked = 0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    world::Point2 a = line[i - 1], b = line[i];
    double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    double d = std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
    if (d < best) best = d, at = walked + t * len;
    walked += len;
  }
  return at;
}

// The polyline between distances s0 and s1 (s0 < s1) of `line`.
std::vector<world::Point2> cut(const std::vector<world::Point2>& line, double s0, double s1) {
  std::vector<world::Point2> out;
  double walked = 0;
  auto point = [&](std::size_t i, double s) {
    world::Point2 a = line[i - 1], b = line[i];
    double len = std::hypot(b.x - a.x, b.y - a.y);
    double t = len > 0 ? (s - walked) / len : 0;
    return world::Point2{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
  };
  for (std::size_t i = 1; i < line.size(); ++i) {
    double len = std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    double end = walked + len;
    if (end >= s0 && walked <= s1) {
      if (out.empty()) out.push_back(point(i, std::max(s0, walked)));
      out.push_back(end <= s1 ? line[i] : point(i, s1));
    }
    walked = end;
  }
  if (out.empty() && !line.empty()) out.push_back(line.back());
  return out;
}

// Drive times from `from` to every waypoint reachable over connections believed open.
std::map<std::string, int> drive_times_from(const world::Connectivity& paths, const std::set<std::string>& closed,
                                            const std::string& from) {
  std::map<std::string, int> cost{{from, 0}};
  std::set<std::pair<int, std::string>> queue{{0, from}};
  while (!queue.empty()) {
    auto [c, at] = *queue.begin();
    queue.erase(queue.begin());
    for (const world::Connection& p : paths.paths) {
      if (p.from != at || (!p.doors.empty() && closed.count(p.doors.front()))) continue;
      int next = c + p.drive_time_s;
      auto it = cost.find(p.to);
      if (it != cost.end() && it->second <= next) continue;
      if (it != cost.end()) queue.erase({it->second, p.to});
      cost[p.to] = next;
      queue.insert({next, p.to});
    }
  }
  return cost;
}

}  // namespace

Belief::Belief(const world::World& world) {
  for (const world::Door& d : world.doors)
    if (!d.open) closed_doors.insert(d.name);
  for (const world::Item& it : world.items) item_scene[it.name] = it.scene;
}

std::string Belief::not_found(const std::string& item, const world::World& world, const world::Connectivity& paths,
                              const std::string& from) {
  std::string& believed = item_scene[item];
  std::vector<std::string>& tried = not_in[item];
  if (!believed.empty()) tried.push_back(believed);
  std::map<std::string, int> cost = drive_times_from(paths, closed_doors, from);
  std::string best;
  int best_cost = std::numeric_limits<int>::max();
  for (const world::Scene& sc : world.scenes) {
    if (std::find(tried.begin(), tried.end(), sc.name) != tried.end()) continue;
    auto it = cost.find(sc.waypoint);
    // A scene that cannot be reached now still beats none: the planner may open a door.
    int c = it == cost.end() ? std::numeric_limits<int>::max() - 1 : it->second;
    if (c < best_cost) best_cost = c, best = sc.name;
  }
  believed = best;
  return best;
}

PlanningState planning_state(const world::World& world, const world::Connectivity& paths, const Belief& belief,
                             const robot::RobotState& seen, const std::string& last_waypoint,
                             const std::string& move_target, bool truth) {
  PlanningState st;
  st.closed_doors = belief.closed_doors;
  st.stuck_doors = belief.stuck_doors;
  st.arm_position = seen.arm_position;
  st.arm_rotation = seen.arm_rotation;
  st.gripper_open = seen.gripper_open;
  st.holding = seen.held;
  using Where = PlanningState::Item::Where;
  for (const auto& [name, item] : seen.items) {
    PlanningState::Item it{name, Where::Nowhere, "", ""};
    bool known = truth || belief.handled.count(name) || item.place != robot::ItemPlace::Scene;
    if (item.place == robot::ItemPlace::Held) it.where = Where::Held;
    else if (item.place == robot::ItemPlace::Person) it.where = Where::Person;
    else if (known && !item.missing && !item.waypoint.empty()) {
      it.where = item.place == robot::ItemPlace::Scene ? Where::Scene : Where::Waypoint;
      it.waypoint = item.waypoint;
      it.scene = item.place == robot::ItemPlace::Scene ? item.scene : "";
    } else if (!known) {
      auto believed = belief.item_scene.find(name);
      if (const world::Scene* scene = believed == belief.item_scene.end() ? nullptr : world.scene(believed->second)) {
        it.where = Where::Scene;
        it.waypoint = scene->waypoint;
        it.scene = scene->name;
      }
    }
    st.items.push_back(std::move(it));
  }
  if (!seen.waypoint.empty()) {
    st.base_at = seen.waypoint;
    return st;
  }
  // Between waypoints: a virtual waypoint on the connection it was driving along.
  const world::Connection* on = nullptr;
  for (const world::Connection& c : paths.paths)
    if (c.from == last_waypoint && c.to == move_target) on = &c;
  if (!on || on->route.size() < 2) {
    st.base_at = seen.nearest_waypoint;
    return st;
  }
  world::VirtualWaypoint here;
  while (world.waypoint(here.name)) here.name += "-";
  double at = along(on->route, seen.pose.at);
  double length = on->length_m;
  std::vector<world::Point2> back = cut(on->route, 0, at), ahead = cut(on->route, at, length);
  std::reverse(back.begin(), back.end());
  back.front() = seen.pose.at;
  ahead.front() = seen.pose.at;
  for (auto* leg : {&back, &ahead}) {
    world::Connection c;
    c.from = here.name;
    c.to = leg == &back ? on->from : on->to;
    c.length_m = leg == &back ? at : std::max(0.0, length - at);
    c.drive_time_s = world::drive_time(world, c.length_m);
    c.route = *leg;
    c.doors = world::doors_crossed(world, c.route);
    if (c.doors.size() <= 1) here.links.push_back(std::move(c));
  }
  for (const world::Door& d : world.doors)
    if (world::reaches_handle(d, seen.pose.at)) here.handles.push_back(d.name);
  st.here = std::move(here);
  return st;
}

void write_state(world::HomeGraph& graph, const world::World& world, const PlanningState& st) {
  for (const world::Door& door : world.doors) graph.set_door_open(door.name, !st.closed_doors.count(door.name));
  for (const world::Door& door : world.doors) graph.set_door_openable(world, door.name, !st.stuck_doors.count(door.name));
  if (st.here) graph.set_base_between(*st.here);
  else graph.set_base_at(st.base_at);
  if (!st.arm_position.empty()) graph.set_arm_pose(st.arm_position, st.arm_rotation);
  graph.set_gripper_open(st.gripper_open);
  using Where = PlanningState::Item::Where;
  for (const PlanningState::Item& it : st.items) switch (it.where) {
      case Where::Waypoint: graph.set_item_at(it.name, it.waypoint); break;
      case Where::Scene: graph.set_item_at(it.name, it.waypoint, it.scene); break;
      case Where::Person: graph.set_item_with_person(it.name); break;
      case Where::Held: break;  // set_holding below
      case Where::Nowhere: graph.set_item_lost(it.name); break;
    }
  graph.set_holding(st.holding);
}

}  // namespace midas::supervisor
