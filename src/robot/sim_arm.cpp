// The simulated arm with named poses, and its gripper with an optical barrier.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "robot/sim_components.hpp"

namespace midas::robot {
namespace {

// Durations from the world's figures; a speed of zero (or a huge stroke) gives a motion that
// never ends rather than an overflow: the scenario's time-out handles it.
Duration from_seconds(double s) {
  constexpr double kForever = 1e9;  // about 32 years
  if (!(s < kForever)) s = kForever;
  if (!(s > 0)) s = 0;
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

double distance(const world::Point3& a, const world::Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

std::string busy_reason(std::string_view component, std::uint64_t request) {
  return std::string(component) + " busy with command #" + std::to_string(request);
}

std::string base_at(const SimWorld& w) {
  return w.robot_waypoint.empty() ? std::string("between waypoints") : "at " + w.robot_waypoint;
}

}  // namespace

// --- Arm

SimArm::SimArm(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink)
    : Component(spec.name, std::move(sink)), spec_(std::move(spec)), world_(world), timings_(timings) {}

void SimArm::on_command(const Command& c) {
  const SimCommand& sc = spec_.command(c);
  const std::string& behaviour = spec_.behaviour(sc, c);
  if (behaviour == "halt") {
    // Stops where the last tick left it: a move cut short leaves the arm between poses.
    if (motion_ && motion_->started && !motion_->barrier && !motion_->fail) {
      world_.arm_position.clear();
      world_.arm_rotation.clear();
      world_.touch();
    }
    motion_.reset();
    return;
  }
  Motion m;
  m.request = c.request_id;
  m.command = &sc;
  if (behaviour == "move_to_pose") {
    m.position = spec_.text(c, sc, "position");
    m.rotation = spec_.text(c, sc, "rotation");
  } else if (behaviour == "reach_until_barrier") {
    m.barrier = true;
    m.object = spec_.text(c, sc, "object");
    std::string field = spec_.field(sc, "stroke_mm");
    std::int64_t mm = integer_arg(c, field);
    if (mm <= 0)
      throw CommandError(name() + "." + c.verb + ": " + field + " must be positive (" + std::to_string(mm) + ")");
    m.max_distance_m = static_cast<double>(mm) / 1000.0;
  } else if (behaviour == "push_door") {
    m.door = spec_.text(c, sc, "door");
  } else {
    throw CommandError(name() + "." + c.verb + ": an arm does not " + behaviour);
  }
  if (motion_)  // one command at a time: the running one goes on
    answer_later(spec_.failure(sc, busy_reason(name(), motion_->request), m.request));
  else
    motion_ = std::move(m);
}

std::optional<std::string> SimArm::unreachable(const std::string& position, const std::string& rotation) const {
  std::vector<const KnownArmPose*> poses = world_.arm_poses(position, rotation);
  if (poses.empty()) return "unknown pose " + position + " " + rotation;
  std::string why;
  for (const KnownArmPose* p : poses) {
    using K = KnownArmPose::Kind;
    if (p->kind == K::SceneApproach) {
      const world::Scene* s = world_.scene(p->owner);
      if (s && s->waypoint == world_.robot_waypoint) return std::nullopt;
      why = "the " + p->owner + " is not in front of the robot (its place is " + (s ? s->waypoint : "?") +
            ", the base is " + base_at(world_) + ")";
    } else if (p->kind == K::ItemApproach) {
      const ItemState* i = world_.item(p->owner);
      if (i && !i->waypoint.empty() && i->waypoint == world_.robot_waypoint) {
        std::optional<std::string> far = world_.beyond_reach(p->owner);
        if (!far) return std::nullopt;
        why = *far;
        continue;
      }
      why = "the " + p->owner + " is not in front of the robot (it is " + world_.where(p->owner) + ", the base is " +
            base_at(world_) + ")";
    } else {
      return std::nullopt;  // the robot's own poses are reachable anywhere
    }
  }
  return why;
}

std::optional<std::string> SimArm::barrier_miss(const std::string& object) const {
  const ItemState* i = world_.item(object);
  if (!i) return "unknown item " + object;
  const world::Item* model = nullptr;
  for (const world::Item& it : world_.world().items)
    if (it.name == object) model = &it;
  if (!model) return "unknown item " + object;
  if (!world_.gripper_open) return "the gripper is closed";
  if (!world_.arm_at(model->approach))
    return "the arm is not at the " + object + "'s approach pose " + model->approach.position + " " +
           model->approach.rotation;
  if (i->place == ItemPlace::Held || i->place == ItemPlace::Person) return "the " + object + " is " + world_.where(object);
  if (i->waypoint != world_.robot_waypoint)
    return "the " + object + " is " + world_.where(object) + ", the base is " + base_at(world_);
  if (i->missing) return "the " + object + " is not there";
  if (std::optional<std::string> far = world_.beyond_reach(object)) return far;
  return std::nullopt;
}

void SimArm::begin(Motion& m, Duration now) {
  m.started = true;
  m.start = now;
  m.from = world_.arm_xyz;
  m.to = world_.arm_xyz;
  double speed = world_.world().robot.arm_speed_m_s;
  if (fail_next_) {
    m.fail = *fail_next_;
    fail_next_.reset();
    return;
  }
  if (!m.door.empty()) {
    const world::Door* d = world_.door(m.door);
    if (!d) {
      m.fail = "unknown door " + m.door;
      return;
    }
    world::Point2 c = d->centre();
    double away = std::hypot(world_.robot_pose.at.x - c.x, world_.robot_pose.at.y - c.y);
    if (!d->openable) {
      m.fail = "the arm cannot open the " + m.door;
    } else if (world_.door_stuck(m.door)) {
      m.fail = "the " + m.door + " is stuck: it does not open";
    } else if (away > d->handle_reach_m + 1e-9) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "the %s's handle is out of reach (%.2f m away, reach %.2f m)", m.door.c_str(), away,
                    d->handle_reach_m);
      m.fail = buf;
    } else {
      m.duration = from_seconds(world_.door_open(m.door) ? timings_.min_arm_move_s : d->opening_time_s);
    }
    return;
  }
  if (!m.barrier) {
    m.fail = unreachable(m.position, m.rotation);
    if (m.fail) return;
    m.to = world_.arm_poses(m.position, m.rotation).front()->pose.xyz;
    double s = std::max(timings_.min_arm_move_s, distance(m.from, m.to) / speed);
    m.duration = from_seconds(s);
    if (!world_.between_jaws.empty()) world_.touch();
    world_.between_jaws.clear();
    return;
  }
  std::optional<std::string> miss = barrier_miss(m.object);
  if (!miss && timings_.barrier_object_distance_m > m.max_distance_m) miss = "the " + m.object + " is beyond reach";
  double travel = miss ? m.max_distance_m : timings_.barrier_object_distance_m;
  m.duration = from_seconds(travel / speed);
  if (miss) {
    // Learnt only at the end of the blind stroke.
    m.fail = "MaxDistance " + std::to_string(static_cast<long long>(std::lround(m.max_distance_m * 1000))) +
             " mm covered without the optical barrier crossing the " + m.object + ": " + *miss;
  }
}

// A motion ends when its duration has passed since its start.
Duration SimArm::next_change(Duration now) const {
  if (!motion_) return kNever;
  if (!motion_->started) return now;
  return std::max(now, motion_->start + motion_->duration);
}

void SimArm::on_advance(Duration now) {
  if (!motion_) return;
  Motion& m = *motion_;
  if (!m.started) {
    begin(m, now);
    // A failure known before moving (unknown pose, out of reach, fault) is answered at once; a
    // blind move learns of its failure at the end of its stroke.
    if (m.fail && m.duration == Duration{0}) {
      Event e = spec_.failure(*m.command, *m.fail, m.request);
      motion_.reset();
      emit(std::move(e));
      return;
    }
  }
  double t = m.duration.count() > 0 ? std::min(1.0, static_cast<double>((now - m.start).count()) /
                                                        static_cast<double>(m.duration.count()))
                                    : 1.0;
  if (!m.barrier && m.door.empty()) {
    if (t > 0) {
      world_.arm_position.clear();
      world_.arm_rotation.clear();
    }
    world_.arm_xyz = {m.from.x + t * (m.to.x - m.from.x), m.from.y + t * (m.to.y - m.from.y),
                      m.from.z + t * (m.to.z - m.from.z)};
    world_.touch();
  }
  if (t < 1.0) return;
  Event e;
  if (m.fail) {
    e = spec_.failure(*m.command, *m.fail, m.request);
  } else if (!m.door.empty()) {
    world_.set_door(m.door, true);
    world_.doors_believed_closed.erase(m.door);
    e = spec_.success(*m.command, {{"door", m.door}}, m.request);
  } else if (m.barrier) {
    world_.between_jaws = m.object;
    world_.touch();
    e = spec_.success(*m.command, {{"object", m.object}}, m.request);
  } else {
    world_.arm_position = m.position;
    world_.arm_rotation = m.rotation;
    world_.arm_xyz = m.to;
    world_.touch();
    e = spec_.success(*m.command, {{"position", m.position}, {"rotation", m.rotation}}, m.request);
  }
  motion_.reset();
  emit(std::move(e));
}

// --- Gripper

SimGripper::SimGripper(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink)
    : Component(spec.name, std::move(sink)), spec_(std::move(spec)), world_(world), timings_(timings) {}

void SimGripper::on_command(const Command& c) {
  Action a;
  a.request = c.request_id;
  const SimCommand& sc = spec_.command(c);
  a.command = &sc;
  const std::string& behaviour = spec_.behaviour(sc, c);  // the action's word checked there
  if (behaviour == "release") {
    a.open = true;
  } else if (behaviour == "grip" || behaviour == "grip_object") {
    a.on_object = behaviour == "grip_object";
  } else {
    throw CommandError(name() + "." + c.verb + ": a gripper does not " + behaviour);
  }
  if (action_)
    answer_later(spec_.failure(sc, busy_reason(name(), action_->request), a.request));
  else
    action_ = std::move(a);
}

void SimGripper::finish(Action& a) {
  if (!a.open) {
    world_.gripper_open = false;
    world_.touch();
    if (!world_.between_jaws.empty() && world_.held.empty()) {
      world_.grip(world_.between_jaws);
    } else if (a.on_object && world_.held.empty()) {
      a.fail = "nothing between the jaws: the gripper closed on air";
    }
    return;
  }
  world_.gripper_open = true;
  world_.touch();
  if (world_.held.empty()) return;
  std::string item = world_.held;
  const world::Robot& robot = world_.world().robot;
  const std::string& at = world_.robot_waypoint;
  // The pose whose role is person_takes gives it to the person (world.yaml's robot.arm.roles).
  const world::ArmPose* to_person = robot.arm.pose(robot.arm.person_takes);
  if (to_person && world_.arm_at(*to_person) && !at.empty() && at == world_.world().person.waypoint) {
    world_.give_to_person(item);
    if (std::string taken = spec_.event("taken"); !taken.empty()) emit({std::move(taken), {{"object", item}}, 0});
    return;
  }
  // It lands where the gripper is.
  for (const world::Scene& s : world_.world().scenes) {
    if (world_.arm_at(s.approach) && s.waypoint == at) {
      world_.put_in_scene(item, s.name, world_.gripper_point());
      return;
    }
  }
  // Anywhere else (a pose for putting things down, or none) it lands at the waypoint.
  world_.put_at_waypoint(item, world_.nearest_waypoint(), world_.gripper_point());
}

Duration SimGripper::next_change(Duration now) const {
  if (!action_) return kNever;
  if (!action_->started) return now;
  return std::max(now, action_->start + from_seconds(timings_.gripper_s));
}

void SimGripper::on_advance(Duration now) {
  if (!action_) return;
  Action& a = *action_;
  if (!a.started) {
    a.started = true;
    a.start = now;
  }
  if (now - a.start < from_seconds(timings_.gripper_s)) return;
  finish(a);
  Event e = a.fail ? spec_.failure(*a.command, *a.fail, a.request)
                   : spec_.success(*a.command, {{"jaws", std::string(world_.gripper_open ? "open" : "closed")}},
                                   a.request);
  action_.reset();
  emit(std::move(e));
}

}  // namespace midas::robot
