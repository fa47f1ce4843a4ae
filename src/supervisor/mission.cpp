#include "supervisor/mission.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "common/files.hpp"
#include "exec/compiled.hpp"
#include "exec/executor.hpp"
#include "exec/registry.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/remote_robot.hpp"
#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "robot/faults.hpp"
#include "robot/sam_handlers.hpp"
#include "robot/sim_robot.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"
#include "world/extract.hpp"
#include "world/route.hpp"
#include "world/world_file.hpp"

namespace midas::supervisor {

std::string_view outcome_name(MissionOutcome o) {
  switch (o) {
    case MissionOutcome::GoalReached: return "goal reached";
    case MissionOutcome::GoalNotReached: return "goal not reached";
    case MissionOutcome::Unsolvable: return "no plan exists";
    case MissionOutcome::PlannerLimit: return "planner limit reached";
    case MissionOutcome::Stopped: return "stopped";
  }
  return "goal not reached";
}

namespace {

// The calling thread's CPU time, in seconds.
double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) / 1e9;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// Passes the executor's news on to the mission's observer, with each state's description.
class ObserverBridge : public exec::ExecutionListener {
 public:
  // `offset`: the mission's time when this scenario started (after earlier plans).
  ObserverBridge(MissionObserver& observer, const scenario::Scenario& sc, std::vector<std::string>& messages,
                 Duration offset)
      : observer_(observer), scenario_(sc), messages_(messages), offset_(offset) {}

  void state_entered(std::string_view, std::string_view state, std::uint64_t, Duration time) override {
    std::string_view note;
    for (const auto& seq : scenario_.sequences)
      if (const scenario::State* s = seq.find(std::string(state))) note = s->note;
    observer_.state_entered(state, note, offset_ + time);
    now_ = offset_ + time;
  }
  void message(std::string_view, std::string_view kind, std::string_view, std::string_view text) override {
    if (kind == "display") messages_.emplace_back(text);
    observer_.message(kind, text, now_);
  }

 private:
  MissionObserver& observer_;
  const scenario::Scenario& scenario_;
  std::vector<std::string>& messages_;
  Duration offset_{0};
  Duration now_{0};
};

// The remote robot's options from the mission's (issue 8).
mqtt::RemoteOptions remote_options(const MissionOptions& o) {
  mqtt::RemoteOptions r;
  r.broker = mqtt::broker_options(o.broker, o.broker_settings);
  r.prefix = o.broker_prefix;
  return r;
}

}  // namespace

struct Mission::Impl {
  std::string dir;
  MissionOptions options;
  std::string domain_file, domain_text;
  pddl::Domain domain;
  translate::HandlerLibrary library;
  world::World world;
  std::vector<robot::Fault> faults;
  // Built once: the inflated grid, and the waypoints' connectivity with every door open (geometry
  // only: which doors each route crosses; whether they are closed is the belief's business).
  std::unique_ptr<world::RoutePlanner> routes;
  world::Connectivity connectivity;

  // Set by emergency_stop() from any thread or a signal handler; the run loop turns it into the
  // User_EmergencyStop event at the next tick, so that the scenario's AllStates block stops the robot.
  std::atomic<bool> stop_requested{false};

  // One plan carried out by the components behind the broker (issue 8); no replanning there yet.
  MissionReport run_remote(std::string_view goal, MissionObserver& observer);
};

Mission::Mission(const std::string& robot_dir, MissionOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dir = robot_dir;
  m.options = std::move(options);
  m.domain_file = robot_dir + "/domain.pddl";
  m.domain_text = read_file(m.domain_file);
  m.domain = pddl::parse_domain(m.domain_text, m.domain_file);
  std::string handlers_file = robot_dir + "/handlers.yaml";
  m.library = translate::read_handler_library(read_file(handlers_file), handlers_file);
  m.world = world::load_world(robot_dir + "/world.yaml");
  m.faults = robot::parse_faults(m.options.faults, m.world, {"--fault", 0, 0});
  m.routes = std::make_unique<world::RoutePlanner>(m.world);
  m.connectivity = world::connect_waypoints(m.world, *m.routes, std::set<std::string>{});
  if (!m.options.broker.empty()) {
    // InputError now rather than at the run: the URL, the login, the TLS files.
    mqtt::broker_options(m.options.broker, m.options.broker_settings);
    if (!m.options.faults.empty())
      throw InputError(Diagnostic{{"--fault", 0, 0}, "faults are injected into the in-process robot; with --broker, "
                                                     "stop a component or publish a door sensor's state instead (docs/mqtt.md)"});
  }
}

Mission::~Mission() = default;

const world::World& Mission::world() const { return impl_->world; }

std::vector<std::string> Mission::suggested_goals() const {
  const world::World& w = impl_->world;
  std::vector<std::string> goals;
  for (const world::Item& item : w.items) {
    goals.push_back("bring " + item.name + " to the person");
    goals.push_back("hand " + item.name + " to the person");
    for (const world::Scene& scene : w.scenes)
      if (scene.name != item.scene) goals.push_back("put " + item.name + " on " + scene.name);
  }
  return goals;
}

void Mission::emergency_stop() { impl_->stop_requested = true; }

namespace {

using Clock = std::chrono::steady_clock;

// "kitchen-door" -> "kitchen door": names as the person reads them.
std::string words(std::string name) {
  std::replace(name.begin(), name.end(), '-', ' ');
  return name;
}

std::string list_words(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("the " + words(names[i]));
  return out;
}

// What the robot believes of the world, beyond what it can see of itself: the doors closed, and
// where the items lie that it has not handled (the world file's word until a look says otherwise).
struct Belief {
  std::set<std::string> closed_doors;
  std::map<std::string, std::string> item_scene;           // believed scene ("" : nowhere known)
  std::map<std::string, std::vector<std::string>> not_in;  // scenes looked in, in vain
  std::set<std::string> handled;                           // items the gripper has held
};

// The trace of attempt `n` (0 the first plan): run.jsonl, run.replan-1.jsonl, ...
std::string trace_of(const std::string& path, int n) {
  if (path.empty() || n == 0) return path;
  std::string suffix = ".replan-" + std::to_string(n);
  std::size_t dot = path.rfind('.');
  std::size_t slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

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

}  // namespace

MissionReport Mission::run(std::string_view goal, MissionObserver& observer) {
  Impl& m = *impl_;
  if (!m.options.broker.empty()) return m.run_remote(goal, observer);
  auto t0 = Clock::now();
  m.stop_requested = false;  // a stop pressed before this mission began is not for it
  MissionReport report;
  world::Goal g = world::parse_goal(m.world, goal);
  report.goal_pddl = g.pddl;

  Belief belief;
  for (const world::Door& d : m.world.doors)
    if (!d.open) belief.closed_doors.insert(d.name);
  for (const world::Item& it : m.world.items) belief.item_scene[it.name] = it.scene;

  robot::SimRobot robot(m.world, *m.routes);
  robot.add_faults(m.faults);
  exec::Executor* current = nullptr;
  std::optional<Clock::time_point> observed;  // wall time of the last failure event
  double observed_cpu = 0;                    // and the thread's CPU time then
  robot.connect([&](const robot::Event& e) {
    if (e.name == "Base_MoveFailed" || e.name == "Camera_ObjectNotFound" || e.name == "Manus_ArmCommandFailed") {
      observed = Clock::now();
      observed_cpu = thread_cpu_seconds();
    }
    if (current) current->post_event(e.name);
  });
  Duration offset{0};                 // the simulated time before the current attempt
  std::string last_waypoint = robot.world().robot_waypoint;
  bool executed = false;

  // The state to plan from: the robot's own state as it is (pose, arm, clamp, what it holds and
  // has handled), the items it has not handled where it believes them, the doors as it believes.
  auto state_now = [&](const std::string& move_target) {
    const robot::SimWorld& w = robot.world();
    world::ProblemState st;
    st.closed_doors = belief.closed_doors;
    for (const std::string& f : w.init_facts()) {
      bool item_fact = f.rfind("(position ", 0) == 0 || f.rfind("(in-scene ", 0) == 0;
      if (f.rfind("(mobile-base ", 0) == 0 || (item_fact)) continue;
      st.facts.push_back(f);
    }
    for (const auto& [name, truth] : w.items()) {
      bool known = belief.handled.count(name) || truth.place != robot::ItemPlace::Scene;
      if (known) {
        if (truth.missing || truth.waypoint.empty()) continue;
        st.facts.push_back("(position " + name + " " + truth.waypoint + ")");
        if (truth.place == robot::ItemPlace::Scene) st.facts.push_back("(in-scene " + name + " " + truth.scene + ")");
        continue;
      }
      const std::string& sc = belief.item_scene[name];
      const world::Scene* scene = m.world.scene(sc);
      if (!scene) continue;  // nowhere known
      st.facts.push_back("(position " + name + " " + scene->waypoint + ")");
      st.facts.push_back("(in-scene " + name + " " + sc + ")");
    }
    const std::string& heading = m.world.robot.heading;
    if (!w.robot_waypoint.empty()) {
      st.facts.push_back("(mobile-base " + w.robot_waypoint + " " + heading + ")");
      return st;
    }
    // Between waypoints: a virtual waypoint on the connection it was driving along.
    const world::Connection* on = nullptr;
    for (const world::Connection& c : m.connectivity.paths)
      if (c.from == last_waypoint && c.to == move_target) on = &c;
    if (!on || on->route.size() < 2) {
      st.facts.push_back("(mobile-base " + w.nearest_waypoint() + " " + heading + ")");
      return st;
    }
    world::VirtualWaypoint here;
    while (m.world.waypoint(here.name)) here.name += "-";
    double at = along(on->route, w.robot_pose.at);
    double length = on->length_m;
    std::vector<world::Point2> back = cut(on->route, 0, at), ahead = cut(on->route, at, length);
    std::reverse(back.begin(), back.end());
    back.front() = w.robot_pose.at;
    ahead.front() = w.robot_pose.at;
    for (auto* leg : {&back, &ahead}) {
      world::Connection c;
      c.from = here.name;
      c.to = leg == &back ? on->from : on->to;
      c.length_m = leg == &back ? at : std::max(0.0, length - at);
      c.drive_time_s = world::drive_time(m.world, c.length_m);
      c.route = *leg;
      c.doors = world::doors_crossed(m.world, c.route);
      if (c.doors.size() <= 1) here.links.push_back(std::move(c));
    }
    for (const world::Door& d : m.world.doors)
      if (world::reaches_handle(d, w.robot_pose.at)) here.handles.push_back(d.name);
    st.facts.push_back("(mobile-base " + here.name + " " + heading + ")");
    st.here = std::move(here);
    return st;
  };

  struct Attempt {
    MissionPlan plan;
    planner::PlannerResult solved;
    pddl::Problem problem;
  };
  auto plan_from = [&](const world::ProblemState& st) {
    auto p0 = Clock::now();
    Attempt a;
    a.plan.goal_request = std::string(goal);
    a.plan.goal_pddl = g.pddl;
    a.plan.problem_pddl = world::write_problem(m.world, m.connectivity, g, &st);
    a.problem = pddl::parse_problem(m.domain, a.plan.problem_pddl, "problem extracted from " + m.world.file);
    planner::PlannerOptions popts;
    popts.heuristic = m.options.heuristic;
    popts.limits.time_seconds = m.options.planner_time_limit_s;
    a.solved = planner::solve(m.domain, a.problem, popts);
    a.plan.planning_seconds = seconds_since(p0);
    if (a.solved.outcome == planner::SearchOutcome::PlanFound) {
      a.plan.plan = a.solved.plan;
      a.plan.cost = a.solved.cost;
      a.plan.scenario = translate::translate(a.plan.plan, m.library, "plan of " + g.pddl);
    }
    return a;
  };
  auto tell = [&](const std::string& text) {
    report.messages.push_back(text);
    try {
      robot.send("display", "show", {{"text", text}, {"type", std::string("HIGH")}});
    } catch (const std::exception&) {
    }
    observer.message("display", text, offset);
  };
  auto finish = [&] {
    report.simulated = offset;
    report.distance_driven_m = robot.world().distance_driven_m;
    if (executed) report.final_facts = robot.world().init_facts();
    report.wall_seconds = seconds_since(t0);
    observer.finished(report);
    return report;
  };
  // Why no plan exists after the belief changed, in words: the closed door that, open, would let
  // a plan through, or the item looked for everywhere.
  auto explain = [&](const world::ProblemState& st) -> std::string {
    for (const std::string& d : st.closed_doors) {
      world::ProblemState open = st;
      open.closed_doors.erase(d);
      if (plan_from(open).solved.outcome == planner::SearchOutcome::PlanFound)
        return "the " + words(d) + " is closed and I cannot open it";
    }
    for (const auto& [item, scenes] : belief.not_in)
      if (belief.item_scene[item].empty() && !scenes.empty())
        return "I cannot find the " + words(item) + ": it is not on " + list_words(scenes);
    return "";
  };

  std::string reason, move_target;
  for (int attempt = 0;; ++attempt) {
    world::ProblemState st = state_now(move_target);
    Attempt a = plan_from(st);
    report.planning_seconds += a.plan.planning_seconds;
    if (a.solved.outcome != planner::SearchOutcome::PlanFound) {
      bool unsolvable = a.solved.outcome == planner::SearchOutcome::Unsolvable;
      report.outcome = unsolvable ? MissionOutcome::Unsolvable : MissionOutcome::PlannerLimit;
      if (!unsolvable)
        report.cause = std::string("the planner stopped before an answer: ") + planner::to_string(a.solved.outcome) +
                       " (limit " + seconds_text(m.options.planner_time_limit_s) + ")";
      else if (std::string why = explain(st); attempt == 0)
        report.cause = "no plan reaches " + g.pddl +
                       (a.solved.unsolvable_reason.empty() ? "" : ": " + a.solved.unsolvable_reason) +
                       (why.empty() ? "" : ": " + why);
      else
        report.cause = why.empty() ? "no plan reaches " + g.pddl + " from here" : why;
      if (attempt > 0) tell("I have stopped: " + report.cause);
      return finish();
    }
    report.plan_length = a.plan.plan.steps.size();
    report.plan_cost = a.plan.cost;
    if (attempt == 0) {
      observer.planned(a.plan);
    } else {
      Replan& r = report.replans.back();
      r.plan_length = report.plan_length;
      r.plan_cost = report.plan_cost;
      r.planning_seconds = a.plan.planning_seconds;
      observer.replanned(r.reason, attempt, a.plan);
    }

    exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
    robot::register_sam_handlers(handlers, robot);
    exec::CompiledScenario compiled = exec::compile(a.plan.scenario, handlers);
    std::vector<std::string> messages;
    ObserverBridge bridge(observer, a.plan.scenario, messages, offset);
    robot::RunObserver run_observer(robot, &bridge);
    exec::ExecOptions eopts;
    // Real time at another speed (midas serve --speed): the simulated clock, paced by this loop.
    const bool paced = m.options.realtime && m.options.time_scale != 1 && m.options.time_scale > 0;
    eopts.clock = m.options.realtime && !paced ? exec::ClockKind::RealTime : exec::ClockKind::Simulated;
    eopts.tick_period = m.options.tick_period;
    eopts.trace_path = trace_of(m.options.trace_path, attempt);
    eopts.listener = &run_observer;
    exec::Executor executor(compiled, eopts);
    current = &executor;
    std::size_t first_event = robot.events().size();
    bool stop_posted = false, first_tick = true;
    executed = true;
    const auto paced_from = std::chrono::steady_clock::now();
    while (executor.step()) {
      if (paced) {
        std::this_thread::sleep_until(paced_from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       executor.now() / m.options.time_scale));
      }
      if (first_tick && attempt > 0 && observed) {
        report.replans.back().latency_seconds = std::chrono::duration<double>(Clock::now() - *observed).count();
        report.replans.back().latency_cpu_seconds = thread_cpu_seconds() - observed_cpu;
      }
      first_tick = false;
      robot.advance(offset + executor.now());
      const robot::SimWorld& w = robot.world();
      if (!w.robot_waypoint.empty()) last_waypoint = w.robot_waypoint;
      if (!w.held.empty()) belief.handled.insert(w.held);
      observer.world_changed(w, offset + executor.now());
      if (m.stop_requested && !stop_posted) {
        executor.post_event("User_EmergencyStop");
        stop_posted = true;
      }
      if (offset + executor.now() >= m.options.max_duration) executor.request_stop();
    }
    current = nullptr;
    offset += executor.now();
    report.messages.insert(report.messages.end(), messages.begin(), messages.end());

    // The goal is checked in the world, not in the plan.
    exec::RunResult result = executor.result();
    if (!result.agents.empty()) report.final_state = result.agents.front().state;
    bool reached = true;
    for (const pddl::Literal& l : a.problem.goal)
      if (robot.world().holds(pddl::to_string(m.domain, a.problem, l.atom)) == l.negated) reached = false;
    if (reached) {
      report.outcome = MissionOutcome::GoalReached;
      report.cause.clear();
      report.failed_state.clear();
      return finish();
    }
    report.outcome = m.stop_requested ? MissionOutcome::Stopped : MissionOutcome::GoalNotReached;
    report.cause = run_observer.failure_report();
    report.failed_state.clear();
    const auto& visits = run_observer.visits();
    for (auto it = visits.rbegin(); it != visits.rend(); ++it)
      if (it->state != "PlanFailed" && it->state != "PlanCompleted") {
        report.failed_state = it->state;
        break;
      }
    if (report.cause.empty() && result.reason == exec::EndReason::StopRequested)
      report.cause = "the mission took longer than its limit of " +
                     std::to_string(std::chrono::duration_cast<std::chrono::seconds>(m.options.max_duration).count()) +
                     " s";
    if (m.stop_requested || result.reason == exec::EndReason::StopRequested) return finish();

    // Did the world disagree in a way a new plan can answer? The failure event says how.
    reason.clear();
    const robot::Event* cause = nullptr;
    for (std::size_t i = first_event; i < robot.events().size(); ++i) {
      const robot::Event& e = robot.events()[i].event;
      if (e.name == "Base_MoveFailed" || e.name == "Camera_ObjectNotFound" || e.name == "Manus_ArmCommandFailed")
        cause = &e;
    }
    auto field = [&](const char* key) -> std::string {
      auto it = cause->fields.find(key);
      if (it == cause->fields.end()) return "";
      const auto* text = std::get_if<std::string>(&it->second);
      return text ? *text : "";
    };
    if (cause && cause->name == "Base_MoveFailed" && !field("door").empty()) {
      std::string door = field("door");
      belief.closed_doors.insert(door);
      move_target = field("target");
      reason = "the " + door + " is closed";
    } else if (cause && cause->name == "Camera_ObjectNotFound" && !field("object").empty()) {
      std::string item = field("object");
      std::string& believed = belief.item_scene[item];
      if (!believed.empty()) belief.not_in[item].push_back(believed);
      reason = "the " + item + " is not on the " + (believed.empty() ? std::string("scene") : believed);
      // The other scenes, nearest first (drive time over the paths believed open).
      std::map<std::string, int> cost;
      std::string from = robot.world().nearest_waypoint();
      cost[from] = 0;
      std::set<std::pair<int, std::string>> queue{{0, from}};
      while (!queue.empty()) {
        auto [c, at] = *queue.begin();
        queue.erase(queue.begin());
        for (const world::Connection& p : m.connectivity.paths) {
          if (p.from != at || (!p.doors.empty() && belief.closed_doors.count(p.doors.front()))) continue;
          int next = c + p.drive_time_s;
          auto it = cost.find(p.to);
          if (it != cost.end() && it->second <= next) continue;
          if (it != cost.end()) queue.erase({it->second, p.to});
          cost[p.to] = next;
          queue.insert({next, p.to});
        }
      }
      std::string best;
      int best_cost = std::numeric_limits<int>::max();
      const auto& tried = belief.not_in[item];
      for (const world::Scene& sc : m.world.scenes) {
        if (std::find(tried.begin(), tried.end(), sc.name) != tried.end()) continue;
        auto it = cost.find(sc.waypoint);
        int c = it == cost.end() ? std::numeric_limits<int>::max() - 1 : it->second;
        if (c < best_cost) best_cost = c, best = sc.name;
      }
      believed = best;
      if (!best.empty()) reason += "; looking on the " + best;
    } else {
      return finish();  // a failure no belief explains: the report says what and where
    }
    if (static_cast<int>(report.replans.size()) >= m.options.max_replans) {
      report.cause = "I tried " + std::to_string(report.replans.size() + 1) + " plan" +
                     (report.replans.empty() ? "" : "s") + " and stopped: " + reason + "\n" + report.cause;
      tell("I have stopped: I tried " + std::to_string(report.replans.size() + 1) +
           (report.replans.empty() ? " plan; " : " plans; ") + reason);
      return finish();
    }
    // The arm stopped between poses: back to the transport pose first (the planner needs a pose).
    if (robot.world().arm_position.empty()) {
      const world::ArmPose& tp = m.world.robot.arm.transport;
      robot.send("arm", "move", {{"position", tp.position}, {"rotation", tp.rotation}});
      for (int i = 0; i < 100000 && robot.arm().busy(); ++i) {
        offset += m.options.tick_period;
        robot.advance(offset);
      }
    }
    Replan r;
    r.attempt = attempt + 1;
    r.reason = reason;
    r.failed_state = report.failed_state;
    report.replans.push_back(std::move(r));
  }
}

MissionReport Mission::Impl::run_remote(std::string_view goal, MissionObserver& observer) {
  Impl& m = *this;
  auto t0 = std::chrono::steady_clock::now();
  m.stop_requested = false;  // a stop pressed before this mission began is not for it
  MissionReport report;

  // Plan: the problem from the world as the world file describes it, and the goal.
  MissionPlan planned;
  planned.goal_request = std::string(goal);
  world::Goal g = world::parse_goal(m.world, goal);
  planned.goal_pddl = g.pddl;
  report.goal_pddl = g.pddl;
  planned.problem_pddl = world::write_problem(m.world, m.connectivity, g);
  pddl::Problem problem = pddl::parse_problem(m.domain, planned.problem_pddl, "problem extracted from " + m.world.file);
  planner::PlannerOptions popts;
  popts.heuristic = m.options.heuristic;
  popts.limits.time_seconds = m.options.planner_time_limit_s;
  planner::PlannerResult solved = planner::solve(m.domain, problem, popts);
  planned.planning_seconds = seconds_since(t0);
  report.planning_seconds = planned.planning_seconds;
  if (solved.outcome != planner::SearchOutcome::PlanFound) {
    report.outcome = solved.outcome == planner::SearchOutcome::Unsolvable ? MissionOutcome::Unsolvable
                                                                          : MissionOutcome::PlannerLimit;
    report.cause = solved.outcome == planner::SearchOutcome::Unsolvable
                       ? "no plan reaches " + g.pddl + (solved.unsolvable_reason.empty() ? "" : ": " + solved.unsolvable_reason)
                       : std::string("the planner stopped before an answer: ") + planner::to_string(solved.outcome) +
                             " (limit " + seconds_text(m.options.planner_time_limit_s) + ")";
    report.wall_seconds = seconds_since(t0);
    observer.finished(report);
    return report;
  }
  planned.plan = solved.plan;
  planned.cost = solved.cost;
  report.plan_length = solved.plan.steps.size();
  report.plan_cost = solved.cost;
  planned.scenario = translate::translate(planned.plan, m.library, "plan of " + g.pddl);
  observer.planned(planned);

  // Execute on the simulated robot: in process, or (issue 8) its components behind the broker.
  std::unique_ptr<robot::SimRobot> sim;
  std::unique_ptr<mqtt::RemoteRobot> remote;
  if (m.options.broker.empty()) {
    sim = std::make_unique<robot::SimRobot>(m.world, *m.routes);
    sim->add_faults(m.faults);
  } else {
    remote = std::make_unique<mqtt::RemoteRobot>(m.world, remote_options(m.options));
    remote->start();  // std::runtime_error naming the broker or the components missing
  }
  robot::CommandPort& robot = sim ? static_cast<robot::CommandPort&>(*sim) : *remote;
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  robot::register_sam_handlers(handlers, robot);
  exec::CompiledScenario compiled = exec::compile(planned.scenario, handlers);

  ObserverBridge bridge(observer, planned.scenario, report.messages, Duration{0});
  robot::RunObserver run_observer(robot, &bridge);
  exec::ExecOptions eopts;
  // Real time at another speed (midas serve --speed): the simulated clock, paced by this loop.
  const bool paced = m.options.realtime && m.options.time_scale != 1 && m.options.time_scale > 0;
  eopts.clock = m.options.realtime && !paced ? exec::ClockKind::RealTime : exec::ClockKind::Simulated;
  eopts.tick_period = m.options.tick_period;
  eopts.trace_path = m.options.trace_path;
  eopts.listener = &run_observer;
  exec::Executor executor(compiled, eopts);
  if (sim) sim->connect(executor);
  else remote->connect(executor);
  bool stop_posted = false;
  const auto paced_from = std::chrono::steady_clock::now();
  while (executor.step()) {
    if (paced) {
      std::this_thread::sleep_until(paced_from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     executor.now() / m.options.time_scale));
    }
    if (sim) sim->advance(executor.now());
    else remote->advance(executor.now());
    observer.world_changed(robot.world(), executor.now());
    if (m.stop_requested && !stop_posted) {
      executor.post_event("User_EmergencyStop");
      stop_posted = true;
    }
    if (executor.now() >= m.options.max_duration) executor.request_stop();
  }
  if (remote) remote->publish_world();

  // The goal is checked in the world, not in the plan.
  exec::RunResult result = executor.result();
  report.simulated = result.time;
  report.distance_driven_m = robot.world().distance_driven_m;
  report.final_facts = robot.world().init_facts();
  if (!result.agents.empty()) report.final_state = result.agents.front().state;
  bool reached = true;
  for (const pddl::Literal& l : problem.goal)
    if (robot.world().holds(pddl::to_string(m.domain, problem, l.atom)) == l.negated) reached = false;
  if (reached) {
    report.outcome = MissionOutcome::GoalReached;
  } else {
    report.outcome = m.stop_requested ? MissionOutcome::Stopped : MissionOutcome::GoalNotReached;
    report.cause = run_observer.failure_report();
    const auto& visits = run_observer.visits();
    for (auto it = visits.rbegin(); it != visits.rend(); ++it)
      if (it->state != "PlanFailed" && it->state != "PlanCompleted") {
        report.failed_state = it->state;
        break;
      }
    if (remote && remote->link_lost()) report.cause = remote->link_error() + (report.cause.empty() ? "" : "\n" + report.cause);
    if (report.cause.empty() && result.reason == exec::EndReason::StopRequested)
      report.cause = "the mission took longer than its limit of " +
                     std::to_string(std::chrono::duration_cast<std::chrono::seconds>(m.options.max_duration).count()) +
                     " s";
  }
  report.wall_seconds = seconds_since(t0);
  observer.finished(report);
  return report;
}

}  // namespace midas::supervisor
