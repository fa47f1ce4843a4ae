#include "supervisor/mission.hpp"

#include <chrono>
#include <cstdio>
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
  ObserverBridge(MissionObserver& observer, const scenario::Scenario& sc, std::vector<std::string>& messages)
      : observer_(observer), scenario_(sc), messages_(messages) {}

  void state_entered(std::string_view, std::string_view state, std::uint64_t, Duration time) override {
    std::string_view note;
    for (const auto& seq : scenario_.sequences)
      if (const scenario::State* s = seq.find(std::string(state))) note = s->note;
    observer_.state_entered(state, note, time);
    now_ = time;
  }
  void message(std::string_view, std::string_view kind, std::string_view, std::string_view text) override {
    if (kind == "display") messages_.emplace_back(text);
    observer_.message(kind, text, now_);
  }

 private:
  MissionObserver& observer_;
  const scenario::Scenario& scenario_;
  std::vector<std::string>& messages_;
  Duration now_{0};
};

// The remote robot's options from the mission's (issue 8).
mqtt::RemoteOptions remote_options(const MissionOptions& o) {
  mqtt::RemoteOptions r;
  r.broker = mqtt::parse_broker_url(o.broker);
  r.broker.username = o.broker_username;
  r.broker.password = o.broker_password;
  r.broker.cafile = o.broker_cafile;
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
  m.faults = robot::parse_faults(m.options.faults, m.world, {"--fault", 0, 0});
  if (!m.options.broker.empty()) {
    mqtt::parse_broker_url(m.options.broker);  // InputError now rather than at the run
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

MissionReport Mission::run(std::string_view goal, MissionObserver& observer) {
  Impl& m = *impl_;
  auto t0 = std::chrono::steady_clock::now();
  m.stop_requested = false;  // a stop pressed before this mission began is not for it
  MissionReport report;

  // Plan: the problem from the world as the world file describes it, and the goal.
  MissionPlan planned;
  planned.goal_request = std::string(goal);
  world::Goal g = world::parse_goal(m.world, goal);
  planned.goal_pddl = g.pddl;
  report.goal_pddl = g.pddl;
  world::RoutePlanner routes(m.world);
  planned.problem_pddl = world::write_problem(m.world, world::connect_waypoints(m.world, routes), g);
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
    sim = std::make_unique<robot::SimRobot>(m.world, routes);
    sim->add_faults(m.faults);
  } else {
    remote = std::make_unique<mqtt::RemoteRobot>(m.world, remote_options(m.options));
    remote->start();  // std::runtime_error naming the broker or the components missing
  }
  robot::CommandPort& robot = sim ? static_cast<robot::CommandPort&>(*sim) : *remote;
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  robot::register_sam_handlers(handlers, robot);
  exec::CompiledScenario compiled = exec::compile(planned.scenario, handlers);

  ObserverBridge bridge(observer, planned.scenario, report.messages);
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
