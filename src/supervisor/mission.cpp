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
#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "planner/validate.hpp"
#include "robot/faults.hpp"
#include "robot/sam_handlers.hpp"
#include "robot/sim_robot.hpp"
#include "supervisor/belief.hpp"
#include "supervisor/remote_link.hpp"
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
  m.faults = robot::run_faults(m.world, m.options.faults);  // the world file's and --fault's
  m.routes = std::make_unique<world::RoutePlanner>(m.world);
  m.connectivity = world::connect_waypoints(m.world, *m.routes, std::set<std::string>{});
  if (!m.options.broker.empty()) {
    // InputError now rather than at the run: the URL, the login, the TLS files.
    mqtt::broker_options(m.options.broker, m.options.broker_settings);
    const char* why = "faults are injected into the in-process robot; with --broker, "
                      "stop a component or publish a door sensor's state instead (docs/mqtt.md)";
    if (!m.world.faults.empty()) throw InputError(Diagnostic{m.world.faults.front().where, why});
    if (!m.options.faults.empty()) throw InputError(Diagnostic{{"--fault", 0, 0}, why});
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

// The trace of attempt `n` (0 the first plan): run.jsonl, run.replan-1.jsonl, ...
std::string trace_of(const std::string& path, int n) {
  if (path.empty() || n == 0) return path;
  std::string suffix = ".replan-" + std::to_string(n);
  std::size_t dot = path.rfind('.');
  std::size_t slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

// The events that answer an action with a failure the world may explain.
bool is_failure(const std::string& name) {
  return name == "Base_MoveFailed" || name == "Camera_ObjectNotFound" || name == "Manus_ArmCommandFailed";
}

std::string field(const robot::Event& e, const char* key) {
  auto it = e.fields.find(key);
  if (it == e.fields.end()) return "";
  const auto* text = std::get_if<std::string>(&it->second);
  return text ? *text : "";
}

// Where the base was last sent: the connection it is on when it stops between waypoints.
std::string last_move_target(const robot::CommandPort& robot) {
  const auto& commands = robot.commands();
  for (auto it = commands.rbegin(); it != commands.rend(); ++it)
    if (it->command.component == "base" && it->command.verb == "move_to") {
      auto t = it->command.args.find("target");
      if (t != it->command.args.end())
        if (const auto* s = std::get_if<std::string>(&t->second)) return *s;
    }
  return "";
}

}  // namespace

MissionReport Mission::run(std::string_view goal, MissionObserver& observer) {
  Impl& m = *impl_;
  auto t0 = Clock::now();
  m.stop_requested = false;  // a stop pressed before this mission began is not for it
  MissionReport report;
  world::Goal g = world::parse_goal(m.world, goal);
  report.goal_pddl = g.pddl;
  Belief belief(m.world);

  // The robot: simulated in this process, or (issue 8) its components behind the broker.
  std::unique_ptr<robot::SimRobot> sim;
  std::unique_ptr<RemoteLink> remote;
  if (m.options.broker.empty()) {
    sim = std::make_unique<robot::SimRobot>(m.world, *m.routes);
    sim->add_faults(m.faults);
  } else {
    remote = open_remote_link(m.world, m.options);  // runtime_error: the broker or the components missing
  }
  robot::CommandPort& robot = sim ? static_cast<robot::CommandPort&>(*sim) : remote->port();

  exec::Executor* current = nullptr;
  std::optional<Clock::time_point> observed;  // wall time of the last observation that mattered
  double observed_cpu = 0;                    // and the thread's CPU time then
  std::vector<robot::Event> home_news;        // door sensors' reports, handled after the tick
  robot.connect([&](const robot::Event& e) {
    if (is_failure(e.name)) {
      observed = Clock::now();
      observed_cpu = thread_cpu_seconds();
    }
    if (e.name == "Home_DoorClosed" || e.name == "Home_DoorOpened") home_news.push_back(e);
    if (current) current->post_event(e.name);
  });
  Duration offset{0};  // the simulated time before the current attempt
  std::string last_waypoint = robot.world().robot_waypoint;
  bool executed = false;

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
    if (remote) remote->publish_world();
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

  std::string reason;
  // What the actions done taught the robot that the world model does not record (the camera
  // recognised the chosen item), kept across a replan that no failure caused.
  std::vector<std::string> carried;
  for (int attempt = 0;; ++attempt) {
    world::ProblemState st =
        planning_state(m.world, m.connectivity, belief, robot.world(), last_waypoint, last_move_target(robot));
    st.facts.insert(st.facts.end(), carried.begin(), carried.end());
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

    // The plan as it is carried out: each action's preconditions are checked just before it
    // starts, in the state the actions done lead to, as corrected by what was observed since.
    planner::PlanProgress progress(m.domain, a.problem, a.plan.plan);
    std::vector<std::string> step_names = translate::state_names(a.plan.plan);
    std::map<std::string, std::size_t, std::less<>> step_of;
    for (std::size_t i = 0; i < step_names.size(); ++i) step_of.emplace(step_names[i], i);
    std::size_t done = 0;     // progress holds the effects of steps [0, done)
    std::size_t running = 0;  // the step being carried out
    std::string changed;      // the last world change observed during this plan, in words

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
    std::string broken;       // why the rest of the plan no longer holds; the next step is refused
    eopts.entry_check = [&](std::string_view, std::string_view state) -> std::string {
      auto it = step_of.find(state);
      if (it == step_of.end()) return "";
      for (; done < it->second; ++done) progress.apply(done);
      running = it->second;
      std::string why = broken.empty() ? progress.check(running) : broken;
      if (why.empty()) return "";
      // The replan starts now: its latency counts from this refusal.
      observed = Clock::now();
      observed_cpu = thread_cpu_seconds();
      return why;
    };
    exec::Executor executor(compiled, eopts);
    current = &executor;
    std::size_t first_event = robot.events().size();
    bool stop_posted = false, first_tick = true;
    std::string interrupted;  // a world change broke the plan while an action ran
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
      // A door sensor's report: the belief and the plan's state follow it. When the rest of the
      // plan no longer holds, a drive in progress stops now (the plan from where it stands beats
      // driving on); any other action finishes, and the next is refused at its entry: the robot
      // replans as soon as it safely can.
      for (const robot::Event& e : home_news) {
        std::string door = field(e, "door");
        bool open = e.name == "Home_DoorOpened";
        if (open) belief.closed_doors.erase(door);
        else belief.closed_doors.insert(door);
        progress.set("(door-open " + door + ")", open);
        progress.set("(door-closed " + door + ")", !open);
        if (open) continue;
        changed = "the " + door + " was reported closed";
        observed = Clock::now();
        observed_cpu = thread_cpu_seconds();
        auto [blocked, why] = progress.first_blocked(running);
        if (blocked < 0 || !broken.empty()) continue;
        broken = changed + " (" + why + ")";
        if (w.robot_waypoint.empty() || blocked == static_cast<int>(running)) {
          robot.send("base", "stop");
          interrupted = changed;
          executor.request_stop();
        }
      }
      home_news.clear();
      observer.world_changed(w, offset + executor.now());
      if (m.stop_requested && !stop_posted) {
        executor.post_event("User_EmergencyStop");
        stop_posted = true;
      }
      if (remote && remote->link_lost()) executor.request_stop();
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
    const exec::AgentOutcome* refused = nullptr;
    for (const exec::AgentOutcome& o : result.agents)
      if (o.status == exec::AgentStatus::Refused) refused = &o;
    if (refused) report.failed_state = refused->refused;
    if (!interrupted.empty()) report.cause = interrupted + "; the robot stopped in " + report.failed_state;
    if (remote && remote->link_lost())
      report.cause = remote->link_error() + (report.cause.empty() ? "" : "\n" + report.cause);
    if (report.cause.empty() && result.reason == exec::EndReason::StopRequested && interrupted.empty())
      report.cause = "the mission took longer than its limit of " +
                     std::to_string(std::chrono::duration_cast<std::chrono::seconds>(m.options.max_duration).count()) +
                     " s";
    if (m.stop_requested || (remote && remote->link_lost())) return finish();
    if (result.reason == exec::EndReason::StopRequested && interrupted.empty()) return finish();

    // Did the world disagree in a way a new plan can answer? The observation says how.
    reason.clear();
    const robot::Event* cause = nullptr;
    for (std::size_t i = first_event; i < robot.events().size(); ++i)
      if (is_failure(robot.events()[i].event.name)) cause = &robot.events()[i].event;
    carried.clear();
    if (!interrupted.empty() || refused) {
      reason = changed.empty() ? report.cause : changed;
      for (std::string& f : progress.facts()) {
        std::string_view predicate = std::string_view(f).substr(1, f.find_first_of(" )") - 1);
        if (!world::observed_predicate(predicate)) carried.push_back(std::move(f));
      }
    } else if (cause && cause->name == "Base_MoveFailed" && !field(*cause, "door").empty()) {
      std::string door = field(*cause, "door");
      belief.closed_doors.insert(door);
      reason = "the " + door + " is closed";
    } else if (cause && cause->name == "Camera_ObjectNotFound" && !field(*cause, "object").empty()) {
      std::string item = field(*cause, "object");
      std::string was = belief.item_scene[item];
      std::string next = belief.not_found(item, m.world, m.connectivity, robot.world().nearest_waypoint());
      reason = "the " + item + " is not on the " + (was.empty() ? std::string("scene") : was);
      if (!next.empty()) reason += "; looking on the " + next;
    } else if (cause && cause->name == "Manus_ArmCommandFailed") {
      // A grasp that missed or a pose not reached: try again from the arm's actual pose.
      std::string why = field(*cause, "reason");
      reason = "the arm failed" + (why.empty() ? std::string() : ": " + why);
    } else {
      return finish();  // a failure no observation explains (a silent component): the report says what and where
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
      std::size_t from = robot.events().size();
      std::uint64_t id = robot.send("arm", "move", {{"position", tp.position}, {"rotation", tp.rotation}});
      auto answered = [&] {
        for (std::size_t i = from; i < robot.events().size(); ++i)
          if (robot.events()[i].event.request_id == id) return true;
        return false;
      };
      for (int i = 0; i < 100000 && !answered(); ++i) {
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

}  // namespace midas::supervisor
