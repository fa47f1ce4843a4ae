#include "supervisor/mission_run.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <functional>
#include <map>
#include <set>
#include <thread>

#include "exec/compiled.hpp"
#include "exec/registry.hpp"
#include "pddl/parser.hpp"
#include "planner/validate.hpp"
#include "package/robot_package.hpp"
#include "package/typed_problem.hpp"
#include "robot/command_handlers.hpp"
#include "translate/translator.hpp"

namespace midas::supervisor {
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
class ObserverBridge : public exec::ExecutionObserver {
 public:
  // `offset`: the mission's time when this scenario started (after earlier plans).
  // `shown`: whether the display can still show a message (it may have died: then the message
  // goes to `unshown`, for the report, and not among the messages shown).
  ObserverBridge(MissionObserver& observer, const scenario::Scenario& sc, std::vector<std::string>& messages,
                 std::vector<std::string>& unshown, std::function<bool()> shown, Duration offset)
      : observer_(observer), scenario_(sc), messages_(messages), unshown_(unshown), shown_(std::move(shown)),
        offset_(offset) {}

  void state_entered(std::string_view, std::string_view state, std::uint64_t, Duration time) override {
    std::string_view note;
    for (const auto& seq : scenario_.sequences)
      if (const scenario::State* s = seq.find(std::string(state))) note = s->note;
    observer_.state_entered(state, note, offset_ + time);
    now_ = offset_ + time;
  }
  void message(const exec::Moment&, std::string_view kind, std::string_view, std::string_view text) override {
    if (kind == "display") (shown_() ? messages_ : unshown_).emplace_back(text);
    observer_.message(kind, text, now_);
  }

 private:
  MissionObserver& observer_;
  const scenario::Scenario& scenario_;
  std::vector<std::string>& messages_;
  std::vector<std::string>& unshown_;
  std::function<bool()> shown_;
  Duration offset_{0};
  Duration now_{0};
};

// "front-door" -> "front door": names as the person reads them.
std::string words(std::string name) {
  std::replace(name.begin(), name.end(), '-', ' ');
  return name;
}

std::string goal_missed_text(const std::vector<std::string>& unmet) {
  std::string facts;
  for (const std::string& f : unmet) facts += (facts.empty() ? "" : ", ") + f;
  return "every action of the plan was carried out, yet the goal does not hold: " + facts;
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

// An event that answers an action with a failure (robot.yaml's `failure: true`).
bool is_failure(const robot::RobotDescription& robot, const std::string& name) {
  const robot::EventSpec* e = robot.event(name);
  return e && e->failure;
}

// A report of the home's own (a door sensor's): an observation of a door that answers no action.
bool is_home_news(const robot::RobotDescription& robot, const std::string& name) {
  const robot::EventSpec* e = robot.event(name);
  using K = robot::Observation::Kind;
  return e && !e->failure && (e->observes.kind == K::DoorClosed || e->observes.kind == K::DoorOpen);
}

std::string field(const robot::Event& e, const char* key) {
  auto it = e.fields.find(key);
  if (it == e.fields.end()) return "";
  const auto* text = std::get_if<std::string>(&it->second);
  return text ? *text : "";
}

// Where the base was last sent (a command with `drives_to` in robot.yaml): the connection it is
// on when it stops between waypoints.
std::string last_move_target(const robot::RobotDescription& description, const robot::CommandPort& robot) {
  const auto& commands = robot.commands();
  for (auto it = commands.rbegin(); it != commands.rend(); ++it) {
    const robot::ComponentSpec* c = description.component(it->command.component);
    const robot::CommandSpec* cmd = c ? c->command(it->command.verb) : nullptr;
    if (!cmd || cmd->drives_to.empty()) continue;
    auto t = it->command.args.find(cmd->drives_to);
    if (t != it->command.args.end())
      if (const auto* s = std::get_if<std::string>(&t->second)) return *s;
  }
  return "";
}

// The facts of the plan's state that the binding does not write (the camera recognised the
// chosen item): known only from the actions carried out, so kept for the next plan.
std::vector<std::string> unobserved(const world::Binding& binding, const std::vector<std::string>& facts) {
  std::set<std::string, std::less<>> bound;
  for (const world::BindingQuery& q : binding.predicates) {
    std::string name = q.name;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    bound.insert(std::move(name));
  }
  std::vector<std::string> out;
  for (const std::string& f : facts) {
    std::string_view predicate = std::string_view(f).substr(1, f.find_first_of(" )") - 1);
    if (!bound.count(predicate)) out.push_back(f);
  }
  return out;
}

// The predicates some action changes: a state's facts of the others are the home's, not the run's.
std::set<int> dynamic_predicates(const pddl::Domain& d) {
  std::set<int> out;
  for (const pddl::Action& a : d.actions) {
    for (const pddl::Atom& x : a.add) out.insert(x.predicate);
    for (const pddl::Atom& x : a.del) out.insert(x.predicate);
  }
  return out;
}

// "(and A B)" of two goals, each "(and ...)" or one literal: one conjunction, flat.
std::string both_goals(const std::string& a, const std::string& b) {
  auto inner = [](const std::string& g) {
    std::size_t open = g.find_first_not_of(" \t\n");
    std::size_t close = g.find_last_not_of(" \t\n");
    if (open == std::string::npos) return std::string();
    std::string t = g.substr(open, close - open + 1);
    if (t.rfind("(and", 0) == 0 && t.size() > 5 && (t[4] == ' ' || t[4] == '(' || t[4] == '\n' || t[4] == '\t'))
      return t.substr(4, t.size() - 5);
    return t;
  };
  return "(and " + inner(a) + " " + inner(b) + ")";
}

}  // namespace

// The plan as it is carried out: each action's preconditions are checked just before it starts,
// in the state the actions done lead to, as corrected by what was observed since.
struct MissionRun::Following {
  Following(const pddl::Domain& domain, const Attempt& a, std::set<std::string> closed)
      : progress(domain, a.problem, a.plan.plan), steps(a.plan.steps), assumed_closed(std::move(closed)) {}
  planner::PlanProgress progress;
  const translate::StepMap& steps;
  // The step whose action starts when `state` is entered: its first state (a later stage of a
  // multi-stage operator goes on with the same action).
  std::optional<std::size_t> starting(std::string_view state) const {
    std::optional<std::size_t> step = steps.step_of(state);
    if (step && steps.first_state(*step) != state) return std::nullopt;
    return step;
  }
  std::size_t done = 0;     // progress holds the effects of steps [0, done)
  std::size_t running = 0;  // the step being carried out
  std::string changed;      // the last world change observed during this plan, in words
  std::string broken;       // why the rest of the plan no longer holds; the next step is refused
  std::string interrupted;  // a world change broke the plan while an action ran
  std::set<std::string> assumed_closed;  // the doors believed closed when the plan was made
  std::set<std::string> reopened;        // of those, the ones reported open since: weigh a new plan
};

MissionRun::MissionRun(Mission::Impl& mission, std::string_view goal, MissionObserver& observer, int id)
    : m_(mission), goal_text_(goal), observer_(observer), t0_(Clock::now()), belief_(mission.world) {
  m_.stop_requested = false;  // a stop pressed before this mission began is not for it
  goal_ = package::understand(m_.requests, goal, m_.slot_values, m_.home_values);
  queue_ = m_.options.queue.get();
  request_ = {id, std::string(goal), goal_.said, goal_.by && goal_.by->urgent};
  report_.goal_pddl = goal_.goal;
  if (!m_.options.robot) throw std::logic_error("a mission without a robot cannot run (MissionOptions::robot)");
  // runtime_error when the robot cannot be reached (the broker or a component missing)
  link_ = m_.options.robot->open(robot::RobotSetup{m_.world, m_.robot, *m_.routes, m_.faults});
  robot_ = &link_->port();
  robot_->connect([this](const robot::Event& e) {
    if (is_failure(m_.robot, e.name)) mark_observed();
    if (is_home_news(m_.robot, e.name)) home_news_.push_back(e);
    if (current_) current_->post_event(e.name);
  });
  last_waypoint_ = robot_->state().waypoint;
}

// The requests of the run, one after the other on the same robot: the first, then (with a
// queue) the urgent one that set it aside or the next waiting one, until none waits, the queue
// is held, or the robot was stopped (the queue is then held: the person decides).
MissionReport MissionRun::run() {
  for (;;) {
    MissionReport r = serve();
    if (!queue_) return r;
    if (r.outcome == MissionOutcome::Stopped || m_.stop_requested || link_lost()) {
      // Requests folded into the stopped one, and an urgent one taken as the stop came, wait with
      // the others: after a stop the person decides what the robot does next.
      if (urgent_) queue_->put_front(*std::exchange(urgent_, std::nullopt));
      if (r.outcome != MissionOutcome::GoalReached)
        for (auto it = merged_.rbegin(); it != merged_.rend(); ++it) queue_->put_front(*it);
      merged_.clear();
      queue_->hold();
      return r;
    }
    merged_.clear();
    std::optional<QueuedRequest> next = urgent_ ? std::exchange(urgent_, std::nullopt) : queue_->take_next();
    while (next && !begin_next(*next)) next = queue_->take_next();
    if (!next) return r;
  }
}

bool MissionRun::begin_next(const QueuedRequest& next) {
  observer_.next_request(next);
  try {
    goal_ = package::understand(m_.requests, next.request, m_.slot_values, m_.home_values);
  } catch (const InputError& e) {
    // Read when it was queued; a package cannot change meanwhile, so this is a defect: said, not hidden.
    report_ = MissionReport{};
    report_.outcome = MissionOutcome::GoalNotReached;
    report_.cause = std::string("the request could not be read: ") + e.what();
    observer_.finished(report_);
    return false;
  }
  request_ = next;
  goal_text_ = next.request;
  report_ = MissionReport{};
  report_.goal_pddl = goal_.goal;
  t0_ = Clock::now();
  weighed_ = 0;
  observer_.accepted(goal_.said);
  return true;
}

MissionReport MissionRun::serve() {
  for (int attempt = 0;; ++attempt) {
    PlanningState st = next_state();
    Attempt a = plan_from(st);
    report_.planning_seconds += a.plan.planning_seconds;
    if (a.solved.outcome != planner::SearchOutcome::PlanFound) {
      std::string door = report_no_plan(a, st, attempt);
      if (attempt > 0) observer_.replan_failed(report_.replans.back().reason, attempt, report_.cause, door);
      std::optional<std::string> reopened = door.empty() ? std::nullopt : wait_for_door(door);
      if (!reopened && urgent_) return set_aside();  // an urgent request ended the wait
      if (!reopened) {
        if (attempt > 0) tell("I have stopped: " + report_.cause);
        return finish();
      }
      report_.outcome = MissionOutcome::GoalNotReached;  // a plan may exist now
      if (replan_limit_reached(*reopened)) return finish();
      start_replan(attempt + 1, *reopened);
      continue;
    }
    if (a.plan.plan.steps.empty()) {  // the goal holds already: nothing to do
      report_.outcome = MissionOutcome::GoalReached;
      report_.cause.clear();
      tell("There is nothing to do: " + std::string(attempt == 0 ? "that is so already" : "it is done"));
      return finish();
    }
    announce(a, attempt);
    Execution x = execute(a, attempt);
    AttemptEnd end = ending(a, x);
    record(end, x);
    if (end == AttemptEnd::GoalReached || end == AttemptEnd::Stopped) return finish();
    if (urgent_) return set_aside();
    // Did the world disagree in a way a new plan can answer? The observation says how.
    std::optional<std::string> reason = lesson(end, x);
    if (!reason) return finish();  // a failure no observation explains: the report says what and where
    // A request folded in is a new goal, not a failure: it counts against no replan limit.
    if (!std::exchange(goal_changed_, false) && replan_limit_reached(*reason)) return finish();
    return_to_pose();
    start_replan(attempt + 1, *reason);
  }
}

void MissionRun::start_replan(int attempt, const std::string& reason) {
  Replan r;
  r.attempt = attempt;
  r.reason = reason;
  r.failed_state = report_.failed_state;
  report_.replans.push_back(std::move(r));
}

// The state to plan from: the robot's actual situation, the belief, and what the actions done
// taught it.
PlanningState MissionRun::next_state() const {
  PlanningState st = planning_state(m_.world, m_.connectivity(), belief_, robot_->state(), last_waypoint_,
                                    last_move_target(m_.robot, *robot_));
  st.carried = carried_;
  return st;
}

std::set<std::string> MissionRun::bound_facts(const PlanningState& st) const {
  world::HomeGraph& g = m_.graph();
  write_state(g, m_.world, st);
  pddl::Problem p = world::bind(m_.domain, g, m_.pkg.binding);
  std::set<std::string> out;
  for (const pddl::Atom& atom : p.init) out.insert(pddl::to_string(m_.domain, p, atom));
  return out;
}

std::set<std::string> MissionRun::world_facts() const {
  return bound_facts(planning_state(m_.world, m_.connectivity(), belief_, robot_->state(), last_waypoint_,
                                    last_move_target(m_.robot, *robot_), true));
}

// The problem is the binding's over the home graph with the robot's state written into it, plus
// the facts only the actions done taught, plus the request's goal: typed all the way; its PDDL
// text is written for the engineer's view and --save only.
MissionRun::Attempt MissionRun::plan_from(const PlanningState& st, const std::string& goal, bool weighing) const {
  auto p0 = Clock::now();
  Attempt a;
  a.plan.goal_request = goal_text_;
  a.plan.goal_pddl = goal;
  world::HomeGraph& g = m_.graph();
  write_state(g, m_.world, st);
  pddl::Problem bound = world::bind(m_.domain, g, m_.pkg.binding);
  for (const std::string& f : st.carried) {
    pddl::Atom atom;
    if (package::atom_of(m_.domain, bound, f, atom)) bound.init.push_back(std::move(atom));
  }
  a.problem = package::with_goal(m_.domain, std::move(bound), goal);
  a.problem.name = goal_.problem_name;
  a.plan.problem_pddl = package::problem_text(m_.domain, a.problem,
                                              "Generated by midas from " + m_.world.file + " for the request: " +
                                                  goal_.request);
  planner::PlannerOptions popts;
  popts.heuristic = m_.options.heuristic;
  popts.limits.time_seconds = m_.options.planner_time_limit_s;
  if (weighing) popts.limits.cancel = &m_.stop_requested;
  a.solved = planner::solve(m_.domain, a.problem, popts);
  a.plan.planning_seconds = seconds_since(p0);
  if (a.solved.outcome == planner::SearchOutcome::PlanFound && !a.solved.plan.steps.empty()) {
    a.plan.plan = a.solved.plan;
    a.plan.cost = a.solved.cost;
    translate::Translation t = translate::translate_plan(a.plan.plan, m_.library, "plan of " + goal);
    a.plan.scenario = std::move(t.scenario);
    a.plan.steps = std::move(t.steps);
    for (const plan::PlanStep& s : a.plan.plan.steps)
      a.plan.said.push_back({package::say(m_.pkg.words, m_.domain, s.action, s.args, package::Audience::Person, m_.labels),
                             package::say(m_.pkg.words, m_.domain, s.action, s.args, package::Audience::Engineer)});
  }
  return a;
}

std::string MissionRun::report_no_plan(const Attempt& a, const PlanningState& st, int attempt) {
  bool unsolvable = a.solved.outcome == planner::SearchOutcome::Unsolvable;
  report_.outcome = unsolvable ? MissionOutcome::Unsolvable : MissionOutcome::PlannerLimit;
  if (!unsolvable) {
    report_.cause = std::string("the planner stopped before an answer: ") + planner::to_string(a.solved.outcome) +
                    " (limit " + seconds_text(m_.options.planner_time_limit_s) + ")";
    return "";
  }
  Explanation why = explain(st);
  if (attempt == 0) {
    report_.cause = "no plan reaches " + goal_.goal +
                    (a.solved.unsolvable_reason.empty() ? "" : ": " + a.solved.unsolvable_reason) +
                    (why.text.empty() ? "" : ": " + why.text);
    return "";  // nothing was tried yet: the goal is refused as it stands
  }
  report_.cause = why.text.empty() ? "no plan reaches " + goal_.goal + " from here" : why.text;
  const world::Door* door = why.door.empty() ? nullptr : m_.world.door(why.door);
  return door && door->sensor && m_.options.door_wait > Duration{0} ? why.door : "";
}

// The robot stopped in front of a closed door it cannot open, and the door has a sensor: it waits
// there for someone to open it (up to door_wait), telling the person. Returns the reason to plan
// again when the door is reported open; nullopt when the wait ends otherwise (its limit, the
// mission's, an emergency stop, the broker lost). Other doors' reports update the belief meanwhile.
std::optional<std::string> MissionRun::wait_for_door(const std::string& door) {
  tell("I am waiting for the " + words(door) + " to be opened: I cannot open it myself");
  const Duration until = std::min(offset_ + m_.options.door_wait, m_.options.max_duration);
  const bool paced = m_.options.realtime;
  const double scale = m_.options.time_scale > 0 ? m_.options.time_scale : 1;
  while (offset_ < until && !m_.stop_requested && !link_lost() && !urgent_) {
    if (queue_ && (urgent_ = queue_->take_urgent())) break;
    if (paced)
      std::this_thread::sleep_for(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          m_.options.tick_period / scale));
    offset_ += m_.options.tick_period;
    robot_->advance(offset_);
    bool opened = false;
    for (const robot::Event& e : home_news_) {
      std::string d = field(e, "door");
      const robot::EventSpec* spec = m_.robot.event(e.name);
      bool open = spec && spec->observes.kind == robot::Observation::Kind::DoorOpen;
      if (open) belief_.closed_doors.erase(d);
      else belief_.closed_doors.insert(d);
      opened = opened || (open && d == door);
    }
    home_news_.clear();
    observer_.world_changed(robot_->state(), offset_);
    if (opened) {
      mark_observed();
      return "the " + door + " was reported open";
    }
  }
  if (m_.stop_requested) report_.outcome = MissionOutcome::Stopped;
  return std::nullopt;
}

// Why no plan exists after the belief changed, in words: the closed door that, open, would let a
// plan through, or the item looked for everywhere.
MissionRun::Explanation MissionRun::explain(const PlanningState& st) const {
  for (const std::string& d : st.closed_doors) {
    PlanningState open = st;
    open.closed_doors.erase(d);
    if (plan_from(open).solved.outcome == planner::SearchOutcome::PlanFound)
      return {"the " + words(d) + " is closed and I cannot open it", d};
  }
  for (const auto& [item, scenes] : belief_.not_in) {
    auto believed = belief_.item_scene.find(item);
    if ((believed == belief_.item_scene.end() || believed->second.empty()) && !scenes.empty())
      return {"I cannot find the " + words(item) + ": it is not on " + list_words(scenes), ""};
  }
  return {};
}

void MissionRun::announce(const Attempt& a, int attempt) {
  report_.plan_length = a.plan.plan.steps.size();
  report_.plan_cost = a.plan.cost;
  if (attempt == 0) {
    observer_.planned(a.plan);
    return;
  }
  Replan& r = report_.replans.back();
  r.plan_length = report_.plan_length;
  r.plan_cost = report_.plan_cost;
  r.planning_seconds = a.plan.planning_seconds;
  observer_.replanned(r.reason, attempt, a.plan);
}

// Runs the plan's scenario on the robot with a new executor, following the plan step by step.
MissionRun::Execution MissionRun::execute(const Attempt& a, int attempt) {
  Following f(m_.domain, a, belief_.closed_doors);
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  robot::register_command_handlers(handlers, m_.robot, *robot_, package::objects_by_type(m_.domain, a.problem));
  exec::CompiledScenario compiled = exec::compile(a.plan.scenario, handlers);
  std::vector<std::string> messages;
  ObserverBridge bridge(observer_, a.plan.scenario, messages, unshown_, [this] { return display_alive(); }, offset_);
  robot::RunObserver run_observer(*robot_, "PlanFailed", &m_.robot, offset_);  // remote robots have no description of their own
  run_observer.say_with([this](std::string_view text) { return m_.person.say(text); });  // the display in the person's words
  exec::ExecOptions eopts;
  // Real time at another speed (midas serve --speed): the simulated clock, paced by this loop.
  const bool paced = m_.options.realtime && m_.options.time_scale != 1 && m_.options.time_scale > 0;
  eopts.clock = m_.options.realtime && !paced ? exec::ClockKind::RealTime : exec::ClockKind::Simulated;
  eopts.tick_period = m_.options.tick_period;
  eopts.trace_path = trace_of(m_.options.trace_path, plans_run_++);  // replans and later requests alike
  eopts.observers = {&run_observer, &bridge};
  eopts.entry_check = [&](std::string_view, std::string_view state) -> std::string {
    std::optional<std::size_t> step = f.starting(state);
    if (!step) return "";
    for (; f.done < *step; ++f.done) f.progress.apply(f.done);
    f.running = *step;
    if (f.broken.empty() && !f.reopened.empty()) {
      mark_observed();  // the weighing counts in the replan's latency
      f.broken = shorter_plan(f);
      if (!f.broken.empty()) return f.broken;
    }
    // A request waiting since the last action started: one trip for both, if cheaper. Never
    // into an urgent request: nothing is to delay it.
    if (f.broken.empty() && queue_ && !request_.urgent && !m_.stop_requested)
      if (std::optional<QueuedRequest> q = queue_->first_after(weighed_)) {
        weighed_ = q->id;
        mark_observed();
        f.broken = merge_with(*q, f);
        if (!f.broken.empty()) return f.broken;
      }
    std::string why = f.broken.empty() ? f.progress.check(f.running) : f.broken;
    if (why.empty()) return "";
    mark_observed();  // the replan starts now: its latency counts from this refusal
    return why;
  };
  exec::Executor executor(compiled, eopts);
  current_ = &executor;
  Execution x;
  x.first_event = robot_->events().size();
  bool stop_posted = false, first_tick = true;
  executed_ = true;
  const auto paced_from = std::chrono::steady_clock::now();
  while (executor.step()) {
    if (paced) {
      std::this_thread::sleep_until(paced_from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     executor.now() / m_.options.time_scale));
    }
    if (first_tick && attempt > 0 && observed_) {
      report_.replans.back().latency_seconds = std::chrono::duration<double>(Clock::now() - *observed_).count();
      report_.replans.back().latency_cpu_seconds = thread_cpu_seconds() - observed_cpu_;
    }
    first_tick = false;
    robot_->advance(offset_ + executor.now());
    const robot::RobotState& w = robot_->state();
    if (!w.waypoint.empty()) last_waypoint_ = w.waypoint;
    if (!w.held.empty()) belief_.handled.insert(w.held);
    take_door_news(f, executor);
    if (queue_ && !urgent_ && !m_.stop_requested) take_urgent(f, executor);
    observer_.world_changed(w, offset_ + executor.now());
    if (m_.stop_requested && !stop_posted) {
      // The package's stop event, which its AllStates block catches; a package without one is
      // stopped by the executor itself, so that no package can swallow the stop.
      if (m_.robot.emergency_event.empty()) executor.request_stop();
      else executor.post_event(m_.robot.emergency_event);
      stop_posted = true;
    }
    if (link_lost()) executor.request_stop();
    if (offset_ + executor.now() >= m_.options.max_duration) executor.request_stop();
  }
  current_ = nullptr;
  offset_ += executor.now();
  report_.messages.insert(report_.messages.end(), messages.begin(), messages.end());

  x.result = executor.result();
  // Every action completed: the plan's state holds the last ones' effects too.
  if (!x.result.agents.empty() && x.result.agents.front().state == translate::kCompletedState)
    for (; f.done < a.plan.plan.steps.size(); ++f.done) f.progress.apply(f.done);
  x.interrupted = f.interrupted;
  x.changed = f.changed;
  x.facts = f.progress.facts();
  x.failure_report = run_observer.failure_report();
  const auto& visits = run_observer.visits();
  for (auto it = visits.rbegin(); it != visits.rend(); ++it)
    if (it->state != "PlanFailed" && it->state != "PlanCompleted") {
      x.last_state = it->state;
      break;
    }
  for (const exec::AgentOutcome& o : x.result.agents)
    if (o.status == exec::AgentStatus::Refused) {
      x.refused = true;
      x.refused_state = o.refused;
    }
  return x;
}

// A door sensor's report: the belief and the plan's state follow it. When the rest of the plan
// no longer holds, a drive in progress stops now (the plan from where it stands beats driving
// on); any other action finishes, and the next is refused at its entry: the robot replans as
// soon as it safely can.
void MissionRun::take_door_news(Following& f, exec::Executor& executor) {
  const robot::RobotState& w = robot_->state();
  for (const robot::Event& e : home_news_) {
    const robot::Observation& seen = m_.robot.event(e.name)->observes;
    std::string door = field(e, seen.field.c_str());
    bool open = seen.kind == robot::Observation::Kind::DoorOpen;
    // The plan's state follows the report: the facts the binding gives with the belief before and
    // after it differ by what the report changed.
    std::set<std::string> before = bound_facts(next_state());
    if (open) belief_.closed_doors.erase(door);
    else belief_.closed_doors.insert(door);
    std::set<std::string> after = bound_facts(next_state());
    for (const std::string& fact : before)
      if (!after.count(fact)) f.progress.set(fact, false);
    for (const std::string& fact : after)
      if (!before.count(fact)) f.progress.set(fact, true);
    if (open && f.assumed_closed.count(door)) f.reopened.insert(door);
    if (!open) f.reopened.erase(door);
    if (open) continue;
    f.changed = "the " + door + " was reported closed";
    mark_observed();
    auto [blocked, why] = f.progress.first_blocked(f.running);
    if (blocked < 0 || !f.broken.empty()) continue;
    f.broken = f.changed + " (" + why + ")";
    if (w.waypoint.empty() || blocked == static_cast<int>(f.running)) {
      stop_drive();
      f.interrupted = f.changed;
      executor.request_stop();
    }
  }
  home_news_.clear();
  // A door reopened while the base drives (a detour, say): weigh a new plan from where it is now.
  // Otherwise the weighing waits for the next action's start (an arm is not stopped halfway).
  if (f.reopened.empty() || !f.broken.empty() || !w.waypoint.empty()) return;
  mark_observed();  // the weighing counts in the replan's latency
  f.broken = shorter_plan(f);
  if (f.broken.empty()) return;
  stop_drive();
  f.interrupted = f.changed;
  executor.request_stop();
}

// A door the plan was made without has been reported open: the plan from here with the belief
// as it is now against the plan from here with those doors still closed (the rest of the running
// plan, at best: the planner is optimal). Worth a change only when shorter by more than
// reopen_saving_s; returns then the reason to refuse the rest, else "". Weighed once per report.
std::string MissionRun::shorter_plan(Following& f) const {
  std::set<std::string> doors = std::move(f.reopened);
  f.reopened.clear();
  PlanningState now = planning_state(m_.world, m_.connectivity(), belief_, robot_->state(), last_waypoint_,
                                     last_move_target(m_.robot, *robot_));
  now.carried = unobserved(m_.pkg.binding, f.progress.facts());
  PlanningState before = now;
  before.closed_doors.insert(doors.begin(), doors.end());
  Attempt open = plan_from(now), closed = plan_from(before);
  if (open.solved.outcome != planner::SearchOutcome::PlanFound ||
      closed.solved.outcome != planner::SearchOutcome::PlanFound)
    return "";
  std::int64_t saving = closed.plan.cost - open.plan.cost;
  if (saving <= m_.options.reopen_saving_s) return "";
  std::string names;
  for (const std::string& d : doors) names += (names.empty() ? "the " : " and the ") + d;
  f.changed = names + (doors.size() > 1 ? " were" : " was") + " reported open: a plan " + std::to_string(saving) +
              " s shorter";
  return f.changed;
}

// A waiting request folded into the running one (docs/supervisor.md, "Requests while busy"). Three
// plans, all optimal: the running goal from here (the best this request can still do), the
// waiting goal from where that plan ends, and both goals from here. Both at once is taken only
// when strictly cheaper than the two one after the other. The emergency stop abandons the
// weighing (the plannings are cancelled): the stop is never delayed by it, and nothing merges.
std::string MissionRun::merge_with(const QueuedRequest& q, Following& f) {
  package::Understood next;
  try {
    next = package::understand(m_.requests, q.request, m_.slot_values, m_.home_values);
  } catch (const InputError&) {
    return "";  // read when it was queued: it stays in the queue, to be refused when its turn comes
  }
  PlanningState now = next_state();
  now.carried = unobserved(m_.pkg.binding, f.progress.facts());
  Attempt rest = plan_from(now, goal_.goal, true);
  if (m_.stop_requested || rest.solved.outcome != planner::SearchOutcome::PlanFound) return "";
  // The state the rest of this request leads to, and the waiting goal from there.
  planner::PlanProgress walk(m_.domain, rest.problem, rest.solved.plan);
  for (std::size_t k = 0; k < rest.solved.plan.steps.size(); ++k) walk.apply(k);
  pddl::Problem after = rest.problem;
  after.init.clear();
  for (const std::string& fact : walk.facts()) {
    pddl::Atom atom;
    if (package::atom_of(m_.domain, after, fact, atom)) after.init.push_back(std::move(atom));
  }
  planner::PlannerOptions popts;
  popts.heuristic = m_.options.heuristic;
  popts.limits.time_seconds = m_.options.planner_time_limit_s;
  popts.limits.cancel = &m_.stop_requested;
  planner::PlannerResult then;
  try {
    then = planner::solve(m_.domain, package::with_goal(m_.domain, std::move(after), next.goal), popts);
  } catch (const InputError&) {
    return "";
  }
  if (m_.stop_requested || then.outcome != planner::SearchOutcome::PlanFound) return "";
  const std::string goal = both_goals(goal_.goal, next.goal);
  Attempt both = plan_from(now, goal, true);
  if (m_.stop_requested || both.solved.outcome != planner::SearchOutcome::PlanFound) return "";
  const std::int64_t one_after_other = rest.solved.cost + then.cost;
  if (both.solved.cost >= one_after_other) return "";
  if (!queue_->take(q.id)) return "";  // cancelled meanwhile
  goal_.goal = goal;
  goal_text_ += " and " + q.request;
  report_.goal_pddl = goal;
  merged_.push_back(q);
  goal_changed_ = true;
  std::string why = "a plan of " + std::to_string(both.solved.cost) + " s instead of " +
                    std::to_string(rest.solved.cost) + " s and then " + std::to_string(then.cost) + " s";
  observer_.merged(q, goal, why);
  f.changed = "taking the waiting request \"" + (q.said.empty() ? q.request : q.said) + "\" on the same trip: " + why;
  return f.changed;
}

void MissionRun::take_urgent(Following& f, exec::Executor& executor) {
  if (request_.urgent) return;  // an urgent request is not set aside for another: that one waits
  urgent_ = queue_->take_urgent();
  if (!urgent_) return;
  observer_.preempted(*urgent_);
  mark_observed();
  f.changed = "an urgent request: " + (urgent_->said.empty() ? urgent_->request : urgent_->said);
  // As for a door that breaks the plan: the drive stops at once (robot.yaml's drive component
  // and its stop command); an arm motion or a grasp finishes, and the next action is refused.
  if (robot_->state().waypoint.empty()) {
    stop_drive();
    f.interrupted = f.changed;
    executor.request_stop();
    return;
  }
  if (f.broken.empty()) f.broken = f.changed;
}

MissionReport MissionRun::set_aside() {
  const std::string said = urgent_->said.empty() ? urgent_->request : urgent_->said;
  return_to_pose(true);  // the arm to the package's safe pose before the urgent plan
  report_.outcome = MissionOutcome::GoalNotReached;
  report_.cause = "set aside for an urgent request (" + said + "); it waits at the front of the queue";
  tell("I am leaving this for now: " + said);
  // Back at the front, the requests folded into it after it (the queue's order kept).
  for (auto it = merged_.rbegin(); it != merged_.rend(); ++it) queue_->put_front(*it);
  merged_.clear();
  queue_->put_front(request_);
  return finish();
}

// The goal is checked in the world, not in the plan.
std::vector<std::string> MissionRun::unmet_goal(const Attempt& a, const Execution& x) const {
  // A goal fact the binding observes is checked in the world; one it does not (the person was
  // told, the cup presented) is known only from the actions carried out: in the plan's state.
  std::vector<std::string> unmet;
  std::set<std::string> now = world_facts();
  std::set<std::string> done(x.facts.begin(), x.facts.end());
  for (const pddl::Literal& l : a.problem.goal) {
    std::string fact = pddl::to_string(m_.domain, a.problem, l.atom);
    bool observed = unobserved(m_.pkg.binding, {fact}).empty();
    bool holds = observed ? now.count(fact) > 0 : done.count(fact) > 0;
    if (holds == l.negated) unmet.push_back(l.negated ? "not " + fact : fact);
  }
  return unmet;
}

AttemptEnd MissionRun::ending(const Attempt& a, const Execution& x) {
  unmet_ = unmet_goal(a, x);
  bool reached = unmet_.empty();
  if (reached) return AttemptEnd::GoalReached;
  if (m_.stop_requested || link_lost()) return AttemptEnd::Stopped;
  if (x.result.reason == exec::EndReason::StopRequested && x.interrupted.empty()) return AttemptEnd::Stopped;
  if (!x.interrupted.empty()) return AttemptEnd::WorldChanged;
  if (emergency_pressed(x)) return AttemptEnd::Stopped;  // the robot's own stop button: no replan
  if (x.refused) return AttemptEnd::Refused;
  for (std::size_t i = x.first_event; i < robot_->events().size(); ++i)
    if (is_failure(m_.robot, robot_->events()[i].event.name)) return AttemptEnd::ActionFailed;
  // The plan ran to its end, every action answered, and the world still differs from the goal:
  // the domain promised what the robot did not do (its effects are wrong or incomplete).
  if (x.result.reason == exec::EndReason::AllAgentsEnded && !x.result.agents.empty() &&
      x.result.agents.front().state == translate::kCompletedState)
    return AttemptEnd::GoalMissed;
  return AttemptEnd::Unexplained;
}

// The package's emergency event came from the robot during the attempt (its stop button).
bool MissionRun::emergency_pressed(const Execution& x) const {
  if (m_.robot.emergency_event.empty()) return false;
  for (std::size_t i = x.first_event; i < robot_->events().size(); ++i)
    if (robot_->events()[i].event.name == m_.robot.emergency_event) return true;
  return false;
}

// The report after an attempt: the outcome so far, where and why it went wrong.
void MissionRun::record(AttemptEnd end, const Execution& x) {
  if (!x.result.agents.empty()) report_.final_state = x.result.agents.front().state;
  if (end == AttemptEnd::GoalReached) {
    report_.outcome = MissionOutcome::GoalReached;
    report_.cause.clear();
    report_.failed_state.clear();
    return;
  }
  report_.outcome = m_.stop_requested || emergency_pressed(x) ? MissionOutcome::Stopped : MissionOutcome::GoalNotReached;
  report_.cause = x.failure_report;
  report_.failed_state = x.refused ? x.refused_state : x.last_state;
  if (!x.interrupted.empty()) report_.cause = x.interrupted + "; the robot stopped in " + report_.failed_state;
  if (link_lost()) report_.cause = link_->link_error() + (report_.cause.empty() ? "" : "\n" + report_.cause);
  if (end == AttemptEnd::GoalMissed) report_.cause = goal_missed_text(unmet_);
  // The executor was stopped by the supervisor: by the time limit only when nothing else asked.
  if (x.result.reason == exec::EndReason::StopRequested && x.interrupted.empty() && !m_.stop_requested &&
      !link_lost() && offset_ >= m_.options.max_duration)
    report_.cause = "the mission took longer than its limit of " +
                    std::to_string(std::chrono::duration_cast<std::chrono::seconds>(m_.options.max_duration).count()) +
                    " s" + (report_.cause.empty() ? "" : "\n" + report_.cause);
}

// What the end of an attempt teaches: the belief updated, and the reason to plan again in words;
// nullopt when no new plan can answer it.
std::optional<std::string> MissionRun::lesson(AttemptEnd end, const Execution& x) {
  carried_.clear();
  if (end == AttemptEnd::WorldChanged || end == AttemptEnd::Refused) {
    carried_ = unobserved(m_.pkg.binding, x.facts);
    return x.changed.empty() ? report_.cause : x.changed;
  }
  if (end == AttemptEnd::GoalMissed) {
    // A new plan from the world as it is now may still reach it; the replan limit ends a domain
    // whose effects the robot never makes true.
    carried_ = unobserved(m_.pkg.binding, x.facts);
    return report_.cause;
  }
  if (end != AttemptEnd::ActionFailed) return std::nullopt;
  if (!link_->dead_components().empty()) return std::nullopt;  // no plan does without a component
  const robot::Event* cause = nullptr;
  for (std::size_t i = x.first_event; i < robot_->events().size(); ++i)
    if (is_failure(m_.robot, robot_->events()[i].event.name)) cause = &robot_->events()[i].event;
  // What the failure tells of the home (robot.yaml's `observes`), and so what a new plan can do.
  const robot::Observation& seen = m_.robot.event(cause->name)->observes;
  const std::string named = seen.field.empty() ? std::string() : field(*cause, seen.field.c_str());
  using Seen = robot::Observation::Kind;
  // A drive, or the approach stage of a grasp, that met a closed door: plan with it closed.
  if (seen.kind == Seen::DoorClosed && !named.empty()) {
    belief_.closed_doors.insert(named);
    return "the " + named + " is closed";
  }
  if (seen.kind == Seen::DoorStuck && !named.empty()) {
    belief_.closed_doors.insert(named);
    belief_.stuck_doors.insert(named);
    return "the " + named + " is stuck: it does not open";
  }
  if (seen.kind == Seen::ItemNotFound && !named.empty()) {
    const std::string& item = named;
    std::string was = belief_.item_scene[item];
    std::string next = belief_.not_found(item, m_.world, m_.connectivity(), robot_->state().nearest_waypoint);
    std::string reason = "the " + item + " is not on the " + (was.empty() ? std::string("scene") : was);
    if (!next.empty()) reason += "; looking on the " + next;
    return reason;
  }
  if (seen.kind == Seen::Retry) {
    // A grasp that missed or a pose not reached: try again from the robot's actual state.
    std::string why = field(*cause, "reason");
    std::string who;  // the component whose command it answers
    for (const robot::LoggedCommand& c : robot_->commands())
      if (cause->request_id != 0 && c.command.request_id == cause->request_id) who = c.command.component;
    return "the " + (who.empty() ? std::string("action") : who) + " failed" + (why.empty() ? std::string() : ": " + why);
  }
  return std::nullopt;
}

bool MissionRun::replan_limit_reached(const std::string& reason) {
  if (static_cast<int>(report_.replans.size()) < m_.options.max_replans) return false;
  std::string plans = std::to_string(report_.replans.size() + 1);
  report_.cause = "I tried " + plans + " plan" + (report_.replans.empty() ? "" : "s") + " and stopped: " + reason +
                  "\n" + report_.cause;
  tell("I have stopped: I tried " + plans + (report_.replans.empty() ? " plan; " : " plans; ") + reason);
  return true;
}

// The drive in progress stops now: the stop command of the component that drives (robot.yaml).
void MissionRun::stop_drive() {
  const robot::ComponentSpec* base = m_.robot.drive_component();
  if (!base) return;
  for (const robot::CommandSpec& c : base->commands)
    if (c.stop) {
      robot_->send(base->name, c.verb);
      return;
    }
}

// The arm stopped between poses: back to a pose the planner knows first (robot.yaml's
// return_to_pose: SAM's transport pose).
void MissionRun::return_to_pose(bool always) {
  const robot::RobotDescription::FixedCommand& back = m_.robot.return_to_pose;
  if (back.component.empty() || (!always && !robot_->state().arm_position.empty())) return;
  robot::Fields fields;
  for (const auto& [k, v] : back.fields) fields.emplace(k, v);
  std::size_t from = robot_->events().size();
  std::uint64_t id = robot_->send(back.component, back.verb, std::move(fields));
  auto answered = [&] {
    for (std::size_t i = from; i < robot_->events().size(); ++i)
      if (robot_->events()[i].event.request_id == id) return true;
    return false;
  };
  for (int i = 0; i < 100000 && !answered() && !m_.stop_requested; ++i) {
    offset_ += m_.options.tick_period;
    robot_->advance(offset_);
  }
}

void MissionRun::tell(const std::string& text) {
  try {
    if (!m_.robot.display.empty())
      robot_->send(m_.robot.display, "show", {{"text", m_.person.say(text)}, {"type", std::string("HIGH")}});
  } catch (const std::exception&) {
  }
  (display_alive() ? report_.messages : unshown_).push_back(text);
  observer_.message("display", text, offset_);
}

bool MissionRun::display_alive() const {
  for (const robot::DeadComponent& d : link_->dead_components())
    if (d.name == m_.robot.display) return false;
  return true;
}

// Components that died during the run: named in the report whatever the outcome, and a goal
// reached without them (a display that showed nothing) is not reported as reached.
void MissionRun::report_dead() {
  std::vector<robot::DeadComponent> dead = link_->dead_components();
  if (dead.empty()) return;
  std::string text;
  for (const robot::DeadComponent& d : dead) {
    char at[32];
    std::snprintf(at, sizeof at, "%.1f s", std::chrono::duration<double>(d.at).count());
    text += (text.empty() ? "" : "; ") + ("the " + d.name + " " + d.why + " at " + at);
  }
  if (!unshown_.empty()) {
    text += "; not shown to the person:";
    for (const std::string& m : unshown_) text += " \"" + m + "\"";
  }
  if (report_.outcome == MissionOutcome::GoalReached) {
    report_.outcome = MissionOutcome::GoalNotReached;
    report_.cause = "the goal holds in the world, but " + text;
  } else {
    report_.cause = text + (report_.cause.empty() ? "" : "\n" + report_.cause);
  }
}

void MissionRun::mark_observed() {
  observed_ = Clock::now();
  observed_cpu_ = thread_cpu_seconds();
}

bool MissionRun::link_lost() const { return link_->link_lost(); }

MissionReport MissionRun::finish() {
  report_dead();
  link_->publish_world();
  report_.simulated = offset_;
  report_.distance_driven_m = robot_->state().distance_driven_m;
  if (executed_) {
    // The world at the end, as the domain's facts that actions change (the binding's view of it).
    std::set<int> dynamic = dynamic_predicates(m_.domain);
    for (const std::string& fact : world_facts()) {
      std::string predicate = fact.substr(1, fact.find_first_of(" )") - 1);
      if (dynamic.count(m_.domain.find_predicate(predicate))) report_.final_facts.push_back(fact);
    }
  }
  report_.wall_seconds = seconds_since(t0_);
  observer_.finished(report_);
  return report_;
}

}  // namespace midas::supervisor
