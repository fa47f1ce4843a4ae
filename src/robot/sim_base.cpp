// The simulated mobile base: follows the route planner's polyline at the world's speed, and
// stops in front of a door that closes on its way.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "robot/sim_components.hpp"

namespace midas::robot {
namespace {

using world::Point2;

double seconds(Duration d) { return std::chrono::duration<double>(d).count(); }

bool inside(const world::Polygon& poly, Point2 p) {
  bool in = false;
  const auto& v = poly.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y) &&
        p.x < (v[j].x - v[i].x) * (p.y - v[i].y) / (v[j].y - v[i].y) + v[i].x)
      in = !in;
  }
  return in;
}

double segment_distance(Point2 p, Point2 a, Point2 b) {
  double dx = b.x - a.x, dy = b.y - a.y;
  double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// Whether a disc of radius r at p touches the polygon.
bool touches(const world::Polygon& poly, Point2 p, double r) {
  if (poly.vertices.size() < 3) return false;
  if (inside(poly, p)) return true;
  const auto& v = poly.vertices;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if (segment_distance(p, v[j], v[i]) < r) return true;
  return false;
}

std::string point_text(Point2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x, p.y);
  return buf;
}

std::string doors_text(const std::set<std::string>& doors) {
  if (doors.empty()) return "no door closed";
  std::string out = doors.size() == 1 ? "door " : "doors ";
  bool first = true;
  for (const auto& d : doors) {
    out += (first ? "" : ", ") + d;
    first = false;
  }
  return out + " closed";
}

}  // namespace

SimBase::SimBase(SimWorld& world, RouteFn routes, const SimTimings& timings, EventSink sink)
    : Component("base", std::move(sink)), world_(world), routes_(std::move(routes)), timings_(timings) {}

void SimBase::set_bumper(bool pressed) { bumper_ = pressed; }

void SimBase::on_command(const Command& c) {
  if (c.verb == "move_to") {
    Move m;
    m.request = c.request_id;
    m.target = string_arg(c, "target");
    m.heading = string_arg(c, "heading");
    move_ = std::move(m);  // a new goal replaces the old one, as a navigation stack does
  } else if (c.verb == "stop") {
    // Stops where the last tick left it: no motion is simulated between ticks.
    move_.reset();
  } else {
    throw CommandError("base: unknown verb '" + c.verb + "' (known: move_to, stop)");
  }
}

void SimBase::begin(Move& m, Duration now) {
  m.started = true;
  m.start = now;
  const world::Waypoint* goal = world_.waypoint(m.target);
  if (!goal) {
    m.fail = "unknown waypoint " + m.target;
    return;
  }
  if (m.heading != world_.world().robot.heading) {
    m.fail = "unknown heading " + m.heading + " (the robot's is " + world_.world().robot.heading + ")";
    return;
  }
  // The route with the doors the robot believes closed: a door closed since is found by driving
  // up to it (check_doors, with the ground truth).
  std::set<std::string> closed = world_.doors_believed_closed;
  std::optional<world::Route> r = routes_ ? routes_(world_.robot_pose.at, goal->pose.at, closed) : std::nullopt;
  if (!r) {
    m.fail = "no route from " + point_text(world_.robot_pose.at) + " to " + m.target + " (" + doors_text(closed) +
             " on the robot's map)";
    return;
  }
  m.route = std::move(*r);
  if (m.route.points.empty()) m.route.points.push_back(world_.robot_pose.at);
  m.along.assign(1, 0.0);
  for (std::size_t i = 1; i < m.route.points.size(); ++i) {
    const Point2 &a = m.route.points[i - 1], &b = m.route.points[i];
    m.along.push_back(m.along.back() + std::hypot(b.x - a.x, b.y - a.y));
  }
  m.limit = m.along.back();
  m.doors_seen = world_.doors_version();
  check_doors(m);
}

// Whether the rest of the route goes through a closed door, by the route planner's rule (the
// robot's centre enters the door's polygon); if so the base will stop at the last checked point
// where it does not yet touch the door (its radius away from it).
void SimBase::check_doors(Move& m) {
  m.doors_seen = world_.doors_version();
  double length = m.along.back();
  m.limit = length;
  m.blocked_by.clear();
  std::set<std::string> closed = world_.closed_doors();
  if (closed.empty()) return;
  double radius = world_.world().robot.radius_m;
  double step = timings_.door_check_step_m > 0 ? timings_.door_check_step_m : 0.05;
  std::vector<const world::Door*> doors;
  for (const std::string& name : closed)
    if (const world::Door* d = world_.door(name)) doors.push_back(d);
  double clear = m.travelled;  // the last point that keeps the robot off every closed door
  for (double d = m.travelled;; d += step) {
    double at = std::min(d, length);
    Point2 p = point_at(m, at, nullptr);
    bool touching = false;
    for (const world::Door* door : doors) {
      if (inside(door->area, p)) {
        m.limit = clear;
        m.blocked_by = door->name;
        return;
      }
      touching = touching || touches(door->area, p, radius);
    }
    if (!touching) clear = at;
    if (at >= length) return;
  }
}

Point2 SimBase::point_at(const Move& m, double distance, double* heading) const {
  const auto& pts = m.route.points;
  std::size_t i = 1;
  while (i < pts.size() && m.along[i] < distance) ++i;
  if (i >= pts.size()) {
    if (heading && pts.size() >= 2)
      *heading = std::atan2(pts.back().y - pts[pts.size() - 2].y, pts.back().x - pts[pts.size() - 2].x);
    return pts.back();
  }
  const Point2 &a = pts[i - 1], &b = pts[i];
  double seg = m.along[i] - m.along[i - 1];
  double t = seg > 0 ? (distance - m.along[i - 1]) / seg : 1.0;
  if (heading) *heading = std::atan2(b.y - a.y, b.x - a.x);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

void SimBase::on_advance(Duration now) {
  if (bumper_ != bumper_sent_) {
    bumper_sent_ = bumper_;
    emit({bumper_ ? "Base_BumperPressed" : "Base_BumperReleased", {}, 0});
  }
  if (!move_) return;
  Move& m = *move_;
  if (!m.started) begin(m, now);
  if (m.fail) {
    Event e{"Base_MoveFailed", {{"reason", *m.fail}, {"target", m.target}}, m.request};
    move_.reset();
    emit(std::move(e));
    return;
  }
  if (m.doors_seen != world_.doors_version()) check_doors(m);

  double speed = world_.world().robot.speed_m_s;
  double reach = std::min(m.limit, speed * seconds(now - m.start));
  if (reach > m.travelled) {
    world_.distance_driven_m += reach - m.travelled;
    m.travelled = reach;
    double heading = world_.robot_pose.theta;
    world_.robot_pose.at = point_at(m, m.travelled, &heading);
    world_.robot_pose.theta = heading;
    world_.robot_waypoint.clear();
    world_.touch();
  }
  if (m.travelled < m.limit) return;
  if (!m.blocked_by.empty()) {
    world_.doors_believed_closed.insert(m.blocked_by);  // seen with its own sensors
    Event e{"Base_MoveFailed",
            {{"reason", "the door " + m.blocked_by + " is closed on the route to " + m.target + "; stopped at " +
                            point_text(world_.robot_pose.at)},
             {"target", m.target},
             {"door", m.blocked_by}},
            m.request};
    move_.reset();
    emit(std::move(e));
    return;
  }
  const world::Waypoint* goal = world_.waypoint(m.target);
  world_.robot_pose = goal->pose;
  world_.robot_waypoint = goal->name;
  world_.touch();
  Event e{"Base_MoveFulfilled", {{"target", m.target}, {"distance_m", m.along.back()}}, m.request};
  move_.reset();
  emit(std::move(e));
}

}  // namespace midas::robot
