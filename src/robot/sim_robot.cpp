#include "robot/sim_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace midas::robot {
namespace {

std::string time_text(Duration d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", std::chrono::duration<double>(d).count());
  return buf;
}

bool is_failure(std::string_view event) {
  return event == "Base_MoveFailed" || event == "Base_ApproachFailed" || event == "Manus_ArmCommandFailed" ||
         event == "Camera_ObjectNotFound" || event == "User_EmergencyStop" || event == "Base_BumperPressed";
}

}  // namespace

SimRobot::SimRobot(const world::World& world, RouteFn routes, SimTimings timings, ApproachFn approaches)
    : timings_(timings), world_(world) {
  EventSink sink = [this](const Event& e) { on_event(e); };
  base_ = std::make_unique<SimBase>(world_, std::move(routes), timings_, sink, std::move(approaches));
  arm_ = std::make_unique<SimArm>(world_, timings_, sink);
  gripper_ = std::make_unique<SimGripper>(world_, timings_, sink);
  camera_ = std::make_unique<SimCamera>(world_, timings_, sink);
  display_ = std::make_unique<SimDisplay>(sink);
  routes_ = {base_.get(), arm_.get(), gripper_.get(), camera_.get(), display_.get()};
}

EventSink SimRobot::sink() {
  return [this](const Event& e) { on_event(e); };
}

void SimRobot::replace(std::unique_ptr<Component> c) {
  for (Component*& route : routes_) {
    if (route->name() == c->name()) {
      route = c.get();
      replacements_.push_back(std::move(c));
      return;
    }
  }
  throw CommandError("no component '" + c->name() + "' to replace (known: base, arm, gripper, camera, display)");
}

void SimRobot::connect(exec::Executor& executor) {
  clock_ = &executor;
  forward_ = [&executor](const Event& e) { executor.post_event(e.name); };
}

Duration SimRobot::now() const { return clock_ ? std::max(now_, clock_->now()) : now_; }

Component* SimRobot::component(std::string_view name) {
  for (Component* c : routes_)
    if (c->name() == name) return c;
  return nullptr;
}

std::uint64_t SimRobot::send(Command c) {
  Component* target = component(c.component);
  if (!target) throw CommandError("no component '" + c.component + "' (known: base, arm, gripper, camera, display)");
  c.request_id = next_request_++;
  commands_.push_back({now(), c});
  target->command(c);
  return c.request_id;
}

std::uint64_t SimRobot::send(std::string component, std::string verb, Fields args) {
  return send(Command{std::move(component), std::move(verb), std::move(args), 0});
}

void SimRobot::add_fault(Fault f) {
  auto pos = std::upper_bound(pending_faults_.begin(), pending_faults_.end(), f.at,
                              [](Duration t, const Fault& x) { return t < x.at; });
  pending_faults_.insert(pos, std::move(f));
}

void SimRobot::add_faults(const std::vector<Fault>& faults) {
  for (const Fault& f : faults) add_fault(f);
}

void SimRobot::apply(const Fault& f) {
  applied_.push_back({now_, f});
  switch (f.kind) {
    case Fault::Kind::DoorClosed:
      world_.set_door(f.arg, false);
      if (const world::Door* d = world_.door(f.arg); d && d->sensor)
        on_event({"Home_DoorClosed", {{"door", f.arg}, {"source", std::string("sensor")}}, 0});
      break;
    case Fault::Kind::DoorOpened:
      world_.set_door(f.arg, true);
      // Someone opened it: the robot knows only if the door's sensor tells it.
      if (const world::Door* d = world_.door(f.arg); d && d->sensor) {
        world_.doors_believed_closed.erase(f.arg);
        on_event({"Home_DoorOpened", {{"door", f.arg}, {"source", std::string("sensor")}}, 0});
      }
      break;
    case Fault::Kind::ArmFails: arm_->fail_next("fault " + f.text + ": the arm failed"); break;
    case Fault::Kind::ObjectMissing:
      if (ItemState* i = world_.item(f.arg)) {
        i->missing = true;
        world_.touch();
      }
      break;
    case Fault::Kind::ObjectMoved: world_.put_in_scene(f.arg, f.scene); break;
    case Fault::Kind::Silent:
      if (Component* c = component(f.arg)) c->set_silent(true);
      break;
    case Fault::Kind::Bumper: base_->set_bumper(true); break;
    case Fault::Kind::EmergencyStop: on_event({"User_EmergencyStop", {{"fault", f.text}}, 0}); break;
  }
}

bool SimRobot::advance(Duration now) {
  now_ = std::max(now_, now);
  if (emergency_pressed_.exchange(false)) on_event({"User_EmergencyStop", {{"source", std::string("button")}}, 0});
  std::size_t due = 0;
  while (due < pending_faults_.size() && pending_faults_[due].at <= now_) apply(pending_faults_[due++]);
  pending_faults_.erase(pending_faults_.begin(), pending_faults_.begin() + static_cast<std::ptrdiff_t>(due));
  for (Component* c : routes_) c->advance(now_);
  bool changed = world_.revision() != seen_revision_;
  seen_revision_ = world_.revision();
  return changed;
}

void SimRobot::on_event(const Event& e) {
  if (e.name == "Base_BumperPressed") bumper_pressed_ = true;
  if (e.name == "Base_BumperReleased") bumper_pressed_ = false;
  events_.push_back({now_, e});
  if (forward_) forward_(e);
}

std::vector<LoggedCommand> CommandPort::unanswered() const {
  const std::vector<LoggedCommand>& commands_ = commands();
  const std::vector<LoggedEvent>& events_ = events();
  std::vector<LoggedCommand> out;
  for (const LoggedCommand& c : commands_) {
    if (c.command.verb == "stop" || c.command.component == "display") continue;
    bool answered = std::any_of(events_.begin(), events_.end(),
                                [&](const LoggedEvent& e) { return e.event.request_id == c.command.request_id; });
    // A later move of the same component replaces (base) or is refused (arm): either way this
    // one's answer never comes, and a stop cancels it.
    if (!answered) out.push_back(c);
  }
  return out;
}

// --- RunObserver

void RunObserver::state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) {
  visits_.push_back({std::string(agent), std::string(state), time});
  if (next_) next_->state_entered(agent, state, tick, time);
}

void RunObserver::agent_ended(const exec::AgentOutcome& outcome, Duration time) {
  ended_.push_back(outcome);
  if (next_) next_->agent_ended(outcome, time);
}

void RunObserver::message(std::string_view agent, std::string_view kind, std::string_view type, std::string_view text) {
  if (kind == "display")
    robot_.send("display", "show", {{"text", std::string(text)}, {"type", std::string(type)}});
  if (next_) next_->message(agent, kind, type, text);
}

std::string RunObserver::failure_report() const { return report(failures()); }

std::string RunObserver::failure_report(const exec::RunResult& result) const { return report(failures(result)); }

std::vector<RunObserver::Failure> RunObserver::failures() const { return find_failures(ended_); }

std::vector<RunObserver::Failure> RunObserver::failures(const exec::RunResult& result) const {
  return find_failures(result.agents);
}

std::vector<RunObserver::Failure> RunObserver::find_failures(const std::vector<exec::AgentOutcome>& agents) const {
  std::vector<Failure> out;
  for (const exec::AgentOutcome& o : agents) {
    bool failed = o.status != exec::AgentStatus::Final || o.state == failed_state_;
    if (!failed) continue;
    Failure f;
    f.agent = o.name;
    if (o.status == exec::AgentStatus::Running) {
      f.state = o.state;
      f.at = robot_.now();
      f.cause = "still running when the run ended";
      out.push_back(std::move(f));
      continue;
    }
    if (o.status == exec::AgentStatus::Refused) {
      f.state = o.refused;
      f.at = robot_.now();
      f.cause = o.error;
      f.refused = true;
      out.push_back(std::move(f));
      continue;
    }
    // The state the agent was in when things went wrong: the one before the failed state.
    const StateVisit* in = nullptr;
    const StateVisit* failed_at = nullptr;
    for (const StateVisit& v : visits_) {
      if (v.agent != o.name) continue;
      if (v.state == failed_state_) {
        failed_at = &v;
        break;
      }
      in = &v;
    }
    Duration t0 = in ? in->at : Duration{0};
    Duration t1 = failed_at ? failed_at->at : robot_.now();
    f.state = in ? in->state : o.state;
    f.at = t1;
    if (!o.error.empty()) {
      f.cause = o.error;
    } else {
      const LoggedEvent* cause = nullptr;
      for (const LoggedEvent& e : robot_.events())
        if (e.at >= t0 && e.at <= t1 && is_failure(e.event.name)) cause = &e;
      if (cause) {
        f.cause = cause->event.name;
        auto reason = cause->event.fields.find("reason");
        if (reason != cause->event.fields.end()) f.cause += ": " + field_text(reason->second);
        f.cause += " (at " + time_text(cause->at) + ")";
      } else if (o.status == exec::AgentStatus::Stopped) {
        f.cause = "the run was stopped";
      } else {
        f.cause = "time-out in the state";
        std::string waiting;
        for (const LoggedCommand& c : robot_.unanswered())
          if (c.at >= t0 && c.at <= t1) waiting += (waiting.empty() ? "" : ", ") + command_text(c.command);
        if (!waiting.empty()) f.cause += ": no answer to " + waiting;
      }
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::string RunObserver::report(const std::vector<Failure>& failures) const {
  if (failures.empty()) return "";
  std::string out;
  for (const Failure& f : failures) {
    if (f.refused)
      out += "agent " + f.agent + " did not start state '" + f.state + "' at " + time_text(f.at) + ": " + f.cause + "\n";
    else if (f.cause == "still running when the run ended")
      out += "agent " + f.agent + " was still in state '" + f.state + "' when the run ended at " + time_text(f.at) + "\n";
    else
      out += "agent " + f.agent + " failed in state '" + f.state + "' at " + time_text(f.at) + ": " + f.cause + "\n";
  }
  for (const AppliedFault& f : robot_.applied_faults())
    out += "  fault " + f.fault.text + " took effect at " + time_text(f.at) + "\n";
  const SimWorld& w = robot_.world();
  char pose[96];
  std::snprintf(pose, sizeof pose, "(%.2f, %.2f)", w.robot_pose.at.x, w.robot_pose.at.y);
  out += "  the base is " + (w.robot_waypoint.empty() ? std::string("between waypoints at ") + pose
                                                       : "at " + w.robot_waypoint) +
         (w.arm_position.empty() ? ", the arm between poses" : ", the arm at " + w.arm_position + " " + w.arm_rotation) +
         (w.held.empty() ? ", the gripper holds nothing" : ", the gripper holds the " + w.held) + "\n";
  return out;
}

}  // namespace midas::robot
