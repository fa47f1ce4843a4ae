#include "robot/robot_state.hpp"

namespace midas::robot {

std::string_view place_name(ItemPlace p) {
  switch (p) {
    case ItemPlace::Scene: return "scene";
    case ItemPlace::Waypoint: return "waypoint";
    case ItemPlace::Held: return "held";
    case ItemPlace::Person: return "person";
  }
  return "?";
}

const ItemState* RobotState::item(std::string_view name) const {
  auto it = items.find(name);
  return it == items.end() ? nullptr : &it->second;
}

bool RobotState::door_open(std::string_view door) const {
  auto it = doors.find(door);
  return it == doors.end() || it->second;
}

RobotState initial_state(const world::World& w) {
  RobotState s;
  if (const world::Waypoint* start = w.waypoint(w.robot.start)) {
    s.pose = start->pose;
    s.waypoint = s.nearest_waypoint = start->name;
  }
  if (const world::ArmPose* rest = w.robot.arm.start_pose()) {  // an armless robot has none
    s.arm_position = rest->position;
    s.arm_rotation = rest->rotation;
    s.arm_xyz = rest->xyz;
  }
  for (const world::Item& i : w.items) {
    ItemState it;
    it.name = i.name;
    if (!i.scene.empty()) {
      it.place = ItemPlace::Scene;
      it.scene = i.scene;
      const world::Scene* sc = w.scene(i.scene);
      it.waypoint = sc ? sc->waypoint : i.waypoint;
    } else {
      it.place = ItemPlace::Waypoint;
      it.waypoint = i.waypoint;
    }
    if (i.name == w.robot.holding) {  // in the clamp from the start
      it.place = ItemPlace::Held;
      it.waypoint.clear();
      s.held = i.name;
    }
    if (it.place != ItemPlace::Held) it.at = world::item_point(w, i);
    s.items.emplace(i.name, std::move(it));
  }
  for (const world::Door& d : w.doors) s.doors[d.name] = d.open;
  return s;
}

}  // namespace midas::robot
