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

std::string names_text(const std::vector<Component*>& components) {
  std::string out;
  for (const Component* c : components) out += (out.empty() ? "" : ", ") + c->name();
  return out.empty() ? "none" : out;
}

}  // namespace

SimRobot::SimRobot(const RobotDescription& description, const world::World& world, RouteFn routes, SimTimings timings,
                   ApproachFn approaches)
    : description_(description), timings_(timings), world_(world) {
  if (std::vector<Diagnostic> problems = check_simulation(description_); !problems.empty())
    throw InputError(std::move(problems));
  EventSink sink = [this](const Event& e) { on_event(e); };
  SimEnvironment env{std::move(routes), std::move(approaches), &timings_};
  for (const ComponentSpec& c : description_.components) specs_.push_back(sim_spec(c, description_));
  for (const SimSpec& spec : specs_) {
    sims_.push_back(make_sim_component(spec, world_, env, sink));
    routes_.push_back(sims_.back().get());
    if (std::string e = spec.event("bumper_pressed"); !e.empty()) bumper_on_.insert(e);
    if (std::string e = spec.event("bumper_released"); !e.empty()) bumper_off_.insert(e);
  }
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
  throw CommandError("no component '" + c->name() + "' to replace (known: " + names_text(routes_) + ")");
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

Component* SimRobot::simulated(std::string_view name) {
  for (const auto& c : sims_)
    if (c->name() == name) return c.get();
  return nullptr;
}

// A door sensor's report, from each component that sends it (the home's).
void SimRobot::door_news(const std::string& role, const std::string& door) {
  for (const SimSpec& spec : specs_) {
    std::string name = spec.event(role);
    if (name.empty()) continue;
    const EventSpec* e = description_.event(name);
    std::string field = e && !e->observes.field.empty() ? e->observes.field : std::string("door");
    on_event({name, {{field, door}, {"source", std::string("sensor")}}, 0});
  }
}

const RobotState& SimRobot::state() const {
  if (!state_ || state_->revision != world_.revision()) state_ = world_.state();
  return *state_;
}

std::uint64_t SimRobot::send(Command c) {
  Component* target = component(c.component);
  if (!target) throw CommandError("no component '" + c.component + "' (known: " + names_text(routes_) + ")");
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
      if (const world::Door* d = world_.door(f.arg); d && d->sensor) door_news("door_closed", f.arg);
      break;
    case Fault::Kind::DoorOpened:
      world_.set_door(f.arg, true);
      // Someone opened it: the robot knows only if the door's sensor tells it.
      if (const world::Door* d = world_.door(f.arg); d && d->sensor) {
        world_.doors_believed_closed.erase(f.arg);
        door_news("door_opened", f.arg);
      }
      break;
    case Fault::Kind::DoorStuck:
      world_.stuck_doors.insert(f.arg);
      world_.touch();
      break;
    case Fault::Kind::ArmFails:
      for (const auto& c : sims_)
        if (auto* arm = dynamic_cast<SimArm*>(c.get())) arm->fail_next("fault " + f.text + ": the arm failed");
      break;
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
    case Fault::Kind::Bumper:
      for (const auto& c : sims_)
        if (auto* base = dynamic_cast<SimBase*>(c.get())) base->set_bumper(true);
      break;
    case Fault::Kind::EmergencyStop:
      if (!description_.emergency_event.empty()) on_event({description_.emergency_event, {{"fault", f.text}}, 0});
      break;
  }
}

bool SimRobot::advance(Duration now) {
  now_ = std::max(now_, now);
  if (emergency_pressed_.exchange(false) && !description_.emergency_event.empty())
    on_event({description_.emergency_event, {{"source", std::string("button")}}, 0});
  std::size_t due = 0;
  while (due < pending_faults_.size() && pending_faults_[due].at <= now_) apply(pending_faults_[due++]);
  pending_faults_.erase(pending_faults_.begin(), pending_faults_.begin() + static_cast<std::ptrdiff_t>(due));
  for (Component* c : routes_) c->advance(now_);
  bool changed = world_.revision() != seen_revision_;
  seen_revision_ = world_.revision();
  return changed;
}

void SimRobot::on_event(const Event& e) {
  if (bumper_on_.count(e.name)) bumper_pressed_ = true;
  if (bumper_off_.count(e.name)) bumper_pressed_ = false;
  events_.push_back({now_, e});
  if (forward_) forward_(e);
}

std::vector<LoggedCommand> CommandPort::unanswered(const RobotDescription* description) const {
  const std::vector<LoggedCommand>& commands_ = commands();
  const std::vector<LoggedEvent>& events_ = events();
  std::vector<LoggedCommand> out;
  for (const LoggedCommand& c : commands_) {
    if (description) {
      const ComponentSpec* component = description->component(c.command.component);
      const CommandSpec* spec = component ? component->command(c.command.verb) : nullptr;
      if (spec && (spec->stop || spec->answers.empty())) continue;  // nothing to wait for
    }
    bool answered = std::any_of(events_.begin(), events_.end(),
                                [&](const LoggedEvent& e) { return e.event.request_id == c.command.request_id; });
    // A later move of the same component replaces (base) or is refused (arm): either way this
    // one's answer never comes, and a stop cancels it.
    if (!answered) out.push_back(c);
  }
  return out;
}

// --- RunObserver

void RunObserver::state_entered(std::string_view agent, std::string_view state, std::uint64_t, Duration time) {
  visits_.push_back({std::string(agent), std::string(state), run_start_ + time});
}

void RunObserver::agent_ended(const exec::AgentOutcome& outcome, Duration) {
  ended_.push_back(outcome);
}

void RunObserver::event_delivered(const exec::Moment& at, std::string_view name, bool, bool) {
  if (description_ && !description_->emergency_event.empty() && name == description_->emergency_event)
    emergencies_.push_back(run_start_ + at.time);
}

void RunObserver::message(const exec::Moment&, std::string_view kind, std::string_view type, std::string_view text) {
  // The executor's messages go to the description's display, by its command that shows a line.
  const ComponentSpec* display = description_ ? description_->component(description_->display) : nullptr;
  if (kind == "display" && display) {
    for (const CommandSpec& c : display->commands) {
      if ((c.simulates.empty() ? c.verb : c.simulates) != "show_line") continue;
      Fields f;
      for (const CommandArg& a : c.args) {
        const std::string& role = a.carries.empty() ? a.field : a.carries;
        if (role == "text") f[a.field] = words_ && type != "STATUS" ? words_(text) : std::string(text);
        if (role == "type") f[a.field] = std::string(type);
      }
      robot_.send(display->name, c.verb, std::move(f));
      break;
    }
  }
}

// An event that explains a failure: a failure of the description, its emergency stop, a bumper
// pressed; without a description, any event with a reason.
bool RunObserver::is_failure(const Event& e) const {
  if (!description_) return e.fields.count("reason") > 0;
  if (e.name == description_->emergency_event) return true;
  const EventSpec* spec = description_->event(e.name);
  return spec && (spec->failure || spec->simulates == "bumper_pressed");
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
        if (e.at >= t0 && e.at <= t1 && is_failure(e.event)) cause = &e;
      auto stop = std::find_if(emergencies_.begin(), emergencies_.end(),
                               [&](Duration at) { return at >= t0 && at <= t1; });
      if (cause) {
        f.cause = cause->event.name;
        auto reason = cause->event.fields.find("reason");
        if (reason != cause->event.fields.end()) f.cause += ": " + field_text(reason->second);
        f.cause += " (at " + time_text(cause->at) + ")";
      } else if (stop != emergencies_.end()) {
        f.cause = description_->emergency_event + ": the emergency stop was requested (at " + time_text(*stop) + ")";
      } else if (o.status == exec::AgentStatus::Stopped) {
        f.cause = "the run was stopped";
      } else {
        f.cause = "time-out in the state";
        std::string waiting;
        for (const LoggedCommand& c : robot_.unanswered(description_))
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
  const RobotState& w = robot_.state();
  char pose[96];
  std::snprintf(pose, sizeof pose, "(%.2f, %.2f)", w.pose.at.x, w.pose.at.y);
  // What the robot has: an arm and a gripper, or a tray (without a description: an arm and a gripper).
  auto has = [this](std::string_view kind) {
    if (!description_) return kind != "tray";
    for (const ComponentSpec& c : description_->components)
      if (c.simulation == kind) return true;
    return false;
  };
  out += "  the base is " + (w.waypoint.empty() ? std::string("between waypoints at ") + pose : "at " + w.waypoint);
  if (has("arm"))
    out += w.arm_position.empty() ? ", the arm between poses" : ", the arm at " + w.arm_position + " " + w.arm_rotation;
  if (has("gripper")) out += w.held.empty() ? ", the gripper holds nothing" : ", the gripper holds the " + w.held;
  if (has("tray")) out += w.held.empty() ? ", the tray carries nothing" : ", the tray carries the " + w.held;
  out += "\n";
  return out;
}

}  // namespace midas::robot
