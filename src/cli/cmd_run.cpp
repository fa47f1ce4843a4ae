// `midas run ROBOT_DIR --goal "bring the keys to me"`: the whole job. Extracts the
// initial state from the world model, plans, translates, executes on the simulated robot, prints
// one line per state with the simulated time, checks the goal in the world and prints a summary.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/broker_flags.hpp"
#include "cli/network_commands.hpp"
#include "robot/robot_state.hpp"
#include "robot/sim_link.hpp"
#include "cli/command.hpp"
#include "cli/registry_choice.hpp"
#include "common/diagnostic.hpp"
#include "plan/plan_io.hpp"
#include "planner/heuristic.hpp"
#include "scenario/isen_xml.hpp"
#include "supervisor/mission.hpp"
#include "supervisor/request_queue.hpp"

namespace {

using namespace midas;

supervisor::Mission* g_mission = nullptr;
extern "C" void on_mission_stop_signal(int) {
  if (g_mission) g_mission->emergency_stop();  // sets a flag: safe in a signal handler
}

double seconds(supervisor::Duration d) { return std::chrono::duration<double>(d).count(); }

std::string stamp(supervisor::Duration t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "[%8.1f s] ", seconds(t));
  return buf;
}

struct Options {
  std::string dir;
  std::string goal;
  std::string requests;  // a requests file, "-" for stdin
  std::vector<std::string> faults;
  std::string trace;
  std::string save;
  bool realtime = false;
  double tick_ms = 10;
  double time_limit = 30;
  double max_minutes = 60;
  int max_replans = 3;
  double door_wait_s = seconds(supervisor::MissionOptions{}.door_wait);
  int reopen_saving_s = supervisor::MissionOptions{}.reopen_saving_s;
  std::string heuristic = planner::kDefaultHeuristic;
  bool quiet = false;
  std::string broker, prefix = "midas";
  double answer_timeout = 5;
  mqtt::BrokerSettings settings;
};

int status_of(supervisor::MissionOutcome o);

// A request of a requests file (--requests): given at `at` (simulated time) to the queue.
struct TimedRequest {
  supervisor::Duration at{0};
  std::string text;
  int line = 0;
  supervisor::Mission::Read read;  // in the person's words, urgent or not
};

// The requests file: one request per line, as `midas robot examples DIR` prints them; blank lines
// and lines starting with # are skipped; "@SECONDS request" gives it at that simulated time (as
// --fault does), else at the start. Throws InputError at FILE:LINE:COL.
std::vector<TimedRequest> read_requests_file(const std::string& path) {
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string name = path == "-" ? "<stdin>" : path;
  if (path != "-") {
    file.open(path);
    if (!file) throw InputError(Diagnostic{{"--requests", 0, 0}, "cannot read the requests file " + path});
    in = &file;
  }
  std::vector<TimedRequest> out;
  std::string line;
  for (int n = 1; std::getline(*in, line); ++n) {
    std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    std::size_t end = line.find_last_not_of(" \t\r");
    std::string text = line.substr(start, end - start + 1);
    TimedRequest r;
    r.line = n;
    if (text[0] == '@') {
      std::size_t space = text.find_first_of(" \t");
      std::string number = text.substr(1, space == std::string::npos ? std::string::npos : space - 1);
      double seconds_at = -1;
      try {
        std::size_t used = 0;
        seconds_at = std::stod(number, &used);
        if (used != number.size()) seconds_at = -1;
      } catch (const std::exception&) {
      }
      if (!(seconds_at >= 0 && seconds_at <= 31536000))
        throw InputError(Diagnostic{{name, n, static_cast<int>(start) + 2},
                                    "expected @SECONDS (0 to a year of simulated time) before the request, got '@" +
                                        number + "'"});
      if (space == std::string::npos)
        throw InputError(Diagnostic{{name, n, static_cast<int>(start) + 1}, "a time but no request after it"});
      r.at = std::chrono::duration_cast<supervisor::Duration>(std::chrono::duration<double>(seconds_at));
      text = text.substr(text.find_first_not_of(" \t", space));
    }
    r.text = text;
    out.push_back(std::move(r));
  }
  if (out.empty()) throw InputError(Diagnostic{{name, 0, 0}, "no request in the requests file"});
  std::stable_sort(out.begin(), out.end(), [](const TimedRequest& a, const TimedRequest& b) { return a.at < b.at; });
  return out;
}

// The progress lines: the plan, then one line per state and what the display shows the person.
class ProgressPrinter : public supervisor::MissionObserver {
 public:
  ProgressPrinter(const Options& o) : o_(o) {}

  // Requests of the requests file still to be given, at their time.
  void give_later(std::vector<TimedRequest> later, supervisor::RequestQueue* queue) {
    later_ = std::move(later);
    queue_ = queue;
  }
  std::vector<TimedRequest>& later() { return later_; }
  int status() const { return status_; }
  bool stopped() const { return stopped_; }

  void world_changed(const robot::RobotState&, supervisor::Duration time) override {
    while (queue_ && !later_.empty() && later_.front().at <= time) {
      given(later_.front(), time);
      later_.erase(later_.begin());
    }
  }
  void given(const TimedRequest& r, supervisor::Duration time) {
    auto added = queue_->add(r.text, r.read.said, r.read.urgent);
    if (!o_.quiet && added)
      std::printf("%s%srequest %d given: %s\n", stamp(time).c_str(), r.read.urgent ? "urgent " : "", added->id,
                  r.text.c_str());
    flush();
  }
  void next_request(const supervisor::QueuedRequest& r) override {
    if (!o_.quiet) std::printf("next request %d: %s\n", r.id, r.request.c_str());
    flush();
  }
  void merged(const supervisor::QueuedRequest& r, std::string_view goal, std::string_view why) override {
    if (o_.quiet) return;
    std::printf("request %d taken on the same trip: %.*s; goal %.*s\n", r.id, static_cast<int>(why.size()), why.data(),
                static_cast<int>(goal.size()), goal.data());
    flush();
  }
  void preempted(const supervisor::QueuedRequest& r) override {
    set_aside_ = true;
    if (!o_.quiet) std::printf("urgent request %d: %s; the running request is set aside\n", r.id, r.request.c_str());
    flush();
  }
  void finished(const supervisor::MissionReport& r) override {
    print_report(r);
    if (r.outcome == supervisor::MissionOutcome::Stopped) stopped_ = true;
    // A request set aside for an urgent one comes back from the queue: its own end counts.
    if (!std::exchange(set_aside_, false) && status_ == cli::kOk) status_ = status_of(r.outcome);
  }

  void planned(const supervisor::MissionPlan& p) override {
    if (!o_.save.empty()) save(p);
    if (o_.quiet) return;
    std::printf("goal: %s\n", p.goal_pddl.c_str());
    std::printf("plan: %zu actions, cost %lld, found in %.1f ms\n", p.plan.steps.size(),
                static_cast<long long>(p.cost), p.planning_seconds * 1e3);
    flush();
  }
  void replanned(std::string_view reason, int attempt, const supervisor::MissionPlan& p) override {
    attempting(reason, attempt);
    planned(p);
  }
  // Said at once, so that the person is not left guessing between the attempt and the outcome.
  void replan_failed(std::string_view reason, int attempt, std::string_view why, std::string_view door) override {
    attempting(reason, attempt);
    if (o_.quiet) return;
    std::printf("replan %d found no plan: %.*s; ", attempt, static_cast<int>(why.size()), why.data());
    if (door.empty())
      std::printf("the mission ends\n");
    else
      std::printf("waiting up to %g s for the %.*s to be reported open\n", o_.door_wait_s, static_cast<int>(door.size()),
                  door.data());
    flush();
  }
  void state_entered(std::string_view state, std::string_view note, supervisor::Duration time) override {
    if (o_.quiet) return;
    std::string line = stamp(time) + std::string(state);
    if (!note.empty()) line += "  (" + std::string(note) + ")";
    std::puts(line.c_str());
    flush();
  }
  void message(std::string_view kind, std::string_view text, supervisor::Duration time) override {
    if (o_.quiet || kind != "display") return;
    std::printf("%s  display: %.*s\n", stamp(time).c_str(), static_cast<int>(text.size()), text.data());
    flush();
  }

 private:
  void flush() {
    if (o_.realtime) std::fflush(stdout);
  }
  void attempting(std::string_view reason, int attempt) {
    if (!o_.quiet)
      std::printf("replanning (%d/%d): %.*s\n", attempt, o_.max_replans, static_cast<int>(reason.size()), reason.data());
  }
  void save(const supervisor::MissionPlan& p) {
    cli::emit(o_.save + "/problem.pddl", p.problem_pddl);
    cli::emit(o_.save + "/plan.txt", plan::write_plan(p.plan, plan::PlanFormat::Table));
    cli::emit(o_.save + "/scenario.xml", scenario::write_isen_xml(p.scenario));
  }
  const Options& o_;
  std::vector<TimedRequest> later_;
  supervisor::RequestQueue* queue_ = nullptr;
  int status_ = cli::kOk;
  bool set_aside_ = false;
  bool stopped_ = false;
  void print_report(const supervisor::MissionReport& r) {
    std::printf("%s: %s\n", std::string(supervisor::outcome_name(r.outcome)).c_str(), r.goal_pddl.c_str());
    if (!r.cause.empty()) {
      if (!r.failed_state.empty()) std::printf("failed in state: %s\n", r.failed_state.c_str());
      std::printf("cause: %s\n", r.cause.c_str());
    }
    for (const supervisor::Replan& rp : r.replans) {
      if (rp.plan_length == 0) {
        std::printf("replan %d: %s (no plan)\n", rp.attempt, rp.reason.c_str());
        continue;
      }
      std::printf("replan %d: %s (plan %zu actions, cost %lld; observation to new scenario %.2f ms, CPU %.2f ms)\n",
                  rp.attempt, rp.reason.c_str(), rp.plan_length, static_cast<long long>(rp.plan_cost),
                  rp.latency_seconds * 1e3, rp.latency_cpu_seconds * 1e3);
    }
    std::printf("summary: plan %zu actions (cost %lld), planning %.1f ms, simulated %.1f s, driven %.2f m, wall %.3f s\n",
                r.plan_length, static_cast<long long>(r.plan_cost), r.planning_seconds * 1e3, seconds(r.simulated),
                r.distance_driven_m, r.wall_seconds);
  }
};

int status_of(supervisor::MissionOutcome o) {
  switch (o) {
    case supervisor::MissionOutcome::GoalReached: return cli::kOk;
    case supervisor::MissionOutcome::Unsolvable: return cli::kUnsolvable;
    case supervisor::MissionOutcome::PlannerLimit: return cli::kLimitReached;
    case supervisor::MissionOutcome::GoalNotReached:
    case supervisor::MissionOutcome::Stopped: return cli::kFailure;
  }
  return cli::kFailure;
}

int run(const Options& o) {
  if (!(o.tick_ms > 0) || o.tick_ms > 60e3)
    throw InputError(Diagnostic{{"--tick-ms", 0, 0}, "must be a positive number of milliseconds, at most 60000"});
  // At most a year: the limit becomes a count of the clock's ticks, which a huge number (or inf) overflows.
  if (!(o.max_minutes > 0 && o.max_minutes <= 525600))
    throw InputError(Diagnostic{{"--max-minutes", 0, 0}, "must be a positive number of minutes, at most 525600 (a year)"});
  supervisor::MissionOptions mo;
  mo.heuristic = o.heuristic;
  mo.planner_time_limit_s = o.time_limit;
  mo.realtime = o.realtime;
  mo.tick_period = std::chrono::duration_cast<supervisor::Duration>(std::chrono::duration<double, std::milli>(o.tick_ms));
  mo.max_duration = std::chrono::duration_cast<supervisor::Duration>(std::chrono::duration<double>(o.max_minutes * 60));
  mo.trace_path = o.trace;
  mo.faults = o.faults;
  if (o.broker.empty()) {
    mo.robot = robot::simulated_robot();
  } else {
    mqtt::broker_options(o.broker, o.settings);  // InputError now rather than at the run: the URL, login, TLS files
    mo.robot = cli::robot_behind_broker({o.broker, o.settings, o.prefix, o.answer_timeout});
  }
  if (o.max_replans < 0) throw InputError(Diagnostic{{"--max-replans", 0, 0}, "must be 0 or more"});
  mo.max_replans = o.max_replans;
  if (!(o.door_wait_s >= 0)) throw InputError(Diagnostic{{"--door-wait", 0, 0}, "must be 0 or more seconds"});
  // Longer than the mission may last is as long as it lasts (and a huge number no overflow).
  double door_wait_s = std::min(o.door_wait_s, o.max_minutes * 60);
  mo.door_wait = std::chrono::duration_cast<supervisor::Duration>(std::chrono::duration<double>(door_wait_s));
  if (o.reopen_saving_s < 0) throw InputError(Diagnostic{{"--reopen-saving", 0, 0}, "must be 0 or more seconds"});
  mo.reopen_saving_s = o.reopen_saving_s;
  std::vector<TimedRequest> requests;
  if (!o.requests.empty()) {
    requests = read_requests_file(o.requests);
    mo.queue = std::make_shared<supervisor::RequestQueue>(requests.size());
  }
  if (o.goal.empty() && requests.empty())
    throw InputError(Diagnostic{{"--goal", 0, 0}, "give a goal (--goal) or a requests file (--requests FILE, - for stdin)"});
  supervisor::Mission mission(o.dir, mo);
  // Every request of the file is read now: one it cannot do is refused at its line, before the robot moves.
  for (TimedRequest& r : requests) {
    try {
      r.read = mission.read_request(r.text);
    } catch (const InputError& e) {
      const Diagnostic& d = e.diagnostics().front();
      throw InputError(Diagnostic{{o.requests == "-" ? "<stdin>" : o.requests, r.line, 1}, d.message});
    }
  }
  ProgressPrinter printer(o);
  // The first request starts the run (--goal, else the file's first); the others join the queue
  // at their time.
  std::string first = o.goal;
  if (first.empty()) {
    first = requests.front().text;
    requests.erase(requests.begin());
  }
  printer.give_later(std::move(requests), mo.queue.get());
  g_mission = &mission;
  auto old_int = std::signal(SIGINT, on_mission_stop_signal);
  auto old_term = std::signal(SIGTERM, on_mission_stop_signal);
  const int first_id = mo.queue ? mo.queue->next_id() : 0;
  printer.world_changed(robot::RobotState{}, supervisor::Duration{0});  // the requests given at the start
  mission.run(first, printer, first_id);
  // Requests timed after the robot had nothing left to do: given now, as a new run (which starts
  // from the world file, as every run does).
  while (!printer.stopped() && mo.queue && !printer.later().empty()) {
    std::vector<TimedRequest> rest = std::move(printer.later());
    printer.later().clear();
    for (std::size_t i = 1; i < rest.size(); ++i) printer.given(rest[i], rest[i].at);
    if (!o.quiet) std::printf("request given after the others had ended: %s (a new run)\n", rest.front().text.c_str());
    mission.run(rest.front().text, printer, mo.queue->next_id());
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  g_mission = nullptr;

  return printer.status();
}

const cli::Registrar reg{
    {"run", "Carry out a goal on the simulated robot: extract, plan, translate, execute, check",
     [](CLI::App& app) {
       auto o = std::make_shared<Options>();
       app.add_option("robot", o->dir, "The robot package's folder (docs/robot-package.md), e.g. examples/sam")->required();
       app.add_option("--goal", o->goal,
                      "What to do: \"bring ITEM to the person\", \"hand ITEM to the person\", \"put ITEM on SCENE\", "
                      "or a PDDL goal in parentheses");
       app.add_option("--requests", o->requests,
                      "Requests given while the robot is busy, one per line (as `midas robot examples DIR` prints "
                      "them; \"@SECONDS request\" gives it at that simulated time), queued and merged as on the page; "
                      "- reads them from stdin. Without --goal the first line starts the run");
       app.add_option("--fault", o->faults, "Inject a fault: NAME[=ARG][@SECONDS] (see docs/robot.md); repeatable");
       app.add_option("--trace", o->trace, "Keep the executor's JSON Lines trace in FILE");
       app.add_option("--save", o->save, "Write problem.pddl, plan.txt and scenario.xml into the existing directory DIR");
       app.add_flag("--realtime", o->realtime, "Run at wall-clock speed instead of the simulated clock");
       app.add_option("--tick-ms", o->tick_ms, "Executor tick in milliseconds (default 10)");
       cli::add_registry_option(app, "--heuristic", o->heuristic, planner::heuristics(), "Planner heuristic: ");
       app.add_option("--time-limit", o->time_limit, "Planner time limit in seconds (default 30)")
           ->check(CLI::PositiveNumber);
       app.add_option("--max-minutes", o->max_minutes, "Abandon the mission after this much run time (default 60)");
       app.add_option("--max-replans", o->max_replans,
                      "Replans allowed when the world disagrees with the plan (default 3; 0: none)");
       app.add_option("--door-wait", o->door_wait_s,
                      "No plan past a closed door that has a sensor: wait this long (simulated seconds) for it to "
                      "be reported open, then plan again (default 300; 0: stop at once)");
       app.add_option("--reopen-saving", o->reopen_saving_s,
                      "A door reported open that the plan goes round: turn back only if the new plan is shorter "
                      "by more than SECONDS of the domain's cost (default 10)");
       app.add_flag("-q,--quiet", o->quiet, "Print only the outcome and the summary");
       // Issue 8: the components as services over MQTT (docs/mqtt.md).
       app.add_option("--broker", o->broker,
                      "Talk to the components through this MQTT broker (mqtt://HOST:PORT or mqtts://...), "
                      "served by `midas component NAME --broker URL`");
       cli::add_broker_settings_flags(app, o->settings);
       app.add_option("--topic-prefix", o->prefix, "Root of the MQTT topics (default midas)");
       app.add_option("--answer-timeout", o->answer_timeout,
                      "With --broker: a component that does not answer a command within SECONDS is taken "
                      "for dead, and the action fails (default 5)")
           ->check(CLI::PositiveNumber);
       return cli::Runner([o] {
         if (!o->broker.empty()) cli::hand_over_to_network_program();
         return run(*o);
       });
     },
     15}};

}  // namespace
