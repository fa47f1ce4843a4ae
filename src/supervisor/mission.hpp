#pragma once
// A mission: one goal of the person carried out by the robot, from the world model to the goal
// checked in the (simulated) world. The steps are the data flow of ARCHITECTURE.md:
//
//   world model --extract--> PDDL problem --plan--> plan --translate--> scenario --execute--> world
//
// `midas run` and the web page (`midas serve`) are shells over this class.
//
//   midas::supervisor::Mission mission(robot_dir, options);   // loads domain, handlers, world
//   ProgressPrinter printer(std::cout);                        // a MissionObserver
//   MissionReport report = mission.run("bring the keys to me", printer);
//   bool ok = report.outcome == MissionOutcome::GoalReached;
//
// Each run starts from the world as the world file describes it. Within a run, when an action
// fails because the world is not as believed (a door found closed, an item not where it was), the
// mission updates its belief, replans from the robot's actual situation and carries on, up to
// max_replans times (docs/supervisor.md). The run happens on the calling thread; emergency_stop() may be called from any thread (a web
// request, a signal handler's flag). Observers are told everything on the mission's thread.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "exec/handler.hpp"
#include "plan/plan.hpp"
#include "planner/heuristic.hpp"
#include "robot/robot_link.hpp"
#include "scenario/scenario.hpp"
#include "supervisor/request_queue.hpp"
#include "translate/translator.hpp"
#include "world/world_model.hpp"

namespace midas::robot {
struct RobotState;
}

namespace midas::supervisor {

using Duration = exec::Duration;

struct MissionOptions {
  std::string heuristic = planner::kDefaultHeuristic;  // a name of planner::heuristics()
  double planner_time_limit_s = 30;  // per planning
  bool realtime = false;             // wall-clock speed instead of the simulated clock
  double time_scale = 1;             // with realtime: simulated seconds per wall-clock second (midas serve --speed)
  Duration tick_period = std::chrono::milliseconds(10);
  Duration max_duration = std::chrono::hours(1);  // simulated time after which the mission is abandoned
  std::string trace_path;            // the executor's JSON Lines trace; empty: none
  std::vector<std::string> faults;   // "NAME[=ARG][@SECONDS]", see docs/robot.md
  // The robot the mission runs on: robot::simulated_robot() (robot/sim_link.hpp), or the
  // components behind an MQTT broker (mqtt/mqtt_link.hpp). The command line chooses; the mission
  // knows only the interface. Null: the mission can plan and list goals, but not run.
  std::shared_ptr<robot::RobotProvider> robot;
  // Replans per goal after the world disagreed with the plan (a door found closed, an item not
  // where it was believed); 0: the first failure ends the mission. docs/supervisor.md.
  int max_replans = 3;
  // A door the plan was made without (believed closed) reported open by its sensor: the robot
  // changes plan only if the new one is shorter by more than this (the domain's cost, seconds).
  // Why a margin: drive times are rounded up to whole seconds per connection, turning round costs
  // time no cost counts, and a door that swings back and forth must not turn the robot each time.
  int reopen_saving_s = 10;
  // No plan after a door was found closed, and that door has a sensor (`sensor: true`): the robot
  // waits where it stopped, this long at most (simulated time), for the door to be reported open,
  // and then plans again. 0: it stops at once, as for a door without a sensor.
  Duration door_wait = std::chrono::minutes(5);
  // The requests given while the robot is busy (docs/supervisor.md, "Requests while busy"): when
  // a request ends (reached, failed, no plan) the run goes on with the next one, on the same
  // robot from where it is; between actions a waiting request is folded into the running goal
  // when the planner proves that cheaper; an urgent one preempts. After an emergency stop the
  // queue is held and the run ends. Null: one request per run.
  std::shared_ptr<RequestQueue> queue;
};

enum class MissionOutcome {
  GoalReached,     // the goal holds in the world at the end
  GoalNotReached,  // the scenario ended (or failed) and the goal does not hold
  Unsolvable,      // the planner proved that no plan reaches the goal
  PlannerLimit,    // the planner hit its time or memory limit
  Stopped,         // emergency stop
};
std::string_view outcome_name(MissionOutcome o);  // "goal reached", ...

// What was planned for the goal: everything the engineer's view shows.
struct MissionPlan {
  std::string goal_request;   // as the person stated it
  std::string goal_pddl;      // what it means: "(holding person keys)"
  std::string problem_pddl;   // the extracted problem
  plan::Plan plan;
  std::int64_t cost = 0;
  double planning_seconds = 0;  // extraction + planning, wall clock
  scenario::Scenario scenario;
  translate::StepMap steps;  // which states carry out which step of `plan`
  // Each step in words (the package's words.yaml): for the person and for the engineer; empty
  // strings for an operator the words do not cover.
  struct Said {
    std::string person, engineer;
  };
  std::vector<Said> said;
  // A replan's: why, and what the robot does now, in the person's words ("The kitchen door is
  // closed; I am going through the hall door to the entrance hall"); empty for the first plan.
  std::string told;
};

// One replan of a mission: why, and how long from the observation to the new scenario running.
struct Replan {
  int attempt = 0;          // 1 for the first replan
  std::string reason;       // "the front-door is closed", "the keys are not on the shelf"
  std::string failed_state; // the plan's state in which the world disagreed
  std::size_t plan_length = 0;
  std::int64_t plan_cost = 0;
  // Wall clock from the failure event (the observation) to the new scenario's first tick.
  double latency_seconds = 0;
  double latency_cpu_seconds = 0;  // the same in the mission thread's CPU time (robust to a busy machine)
  double planning_seconds = 0;     // of which extraction + planning (wall clock)
};

struct MissionReport {
  MissionOutcome outcome = MissionOutcome::GoalNotReached;
  std::string goal_pddl;
  std::size_t plan_length = 0;
  std::int64_t plan_cost = 0;
  double planning_seconds = 0;
  double wall_seconds = 0;         // the whole mission, wall clock
  Duration simulated{0};           // the execution's duration on the run's clock
  double distance_driven_m = 0;
  std::string final_state;         // where the scenario ended (PlanCompleted, PlanFailed, ...)
  std::string failed_state;        // the plan's state in which things went wrong; empty if none
  std::string cause;               // why, in words: "Base_Blocked: the front-door is closed"
  std::vector<std::string> messages;  // what the display showed the person, in order
  // The world at the end, as the domain's dynamic facts: "(standing-at w5)", "(holding person
  // keys)", ...: the facts of the predicates some action changes, as the binding gives
  // them for the robot's world at the end; empty when nothing was executed.
  std::vector<std::string> final_facts;
  std::vector<Replan> replans;     // in order; plan_length and plan_cost above are the last plan's
};

class MissionObserver {
 public:
  virtual ~MissionObserver() = default;
  // The request was understood, before planning: `said` is it in the person's words (its
  // confirm sentence, "Bring the keys to me"); empty for a PDDL goal.
  virtual void accepted(std::string_view /*said*/) {}
  virtual void planned(const MissionPlan& /*plan*/) {}
  // A new plan after the world disagreed (attempt 1, 2, ...), before it runs. By default it is
  // passed on to planned().
  virtual void replanned(std::string_view /*reason*/, int /*attempt*/, const MissionPlan& plan) { planned(plan); }
  // A replan (attempt 1, 2, ...) that found no plan: `why` in words (the report's cause). The robot
  // then waits for `awaited_door` to be reported open (up to MissionOptions::door_wait) and plans
  // again; empty, the mission ends.
  virtual void replan_failed(std::string_view /*reason*/, int /*attempt*/, std::string_view /*why*/,
                             std::string_view /*awaited_door*/) {}
  // A state of the scenario was entered; `note` is the translator's description of the action.
  virtual void state_entered(std::string_view /*state*/, std::string_view /*note*/, Duration /*time*/) {}
  // What the display shows the person, and the executor's log lines (kind "display" or "log").
  virtual void message(std::string_view /*kind*/, std::string_view /*text*/, Duration /*time*/) {}
  // Called after every tick with the world as it is now (100 times per simulated second with the
  // default tick): copy what you need, and throttle what you send on.
  virtual void world_changed(const robot::RobotState& /*robot*/, Duration /*time*/) {}
  virtual void finished(const MissionReport& /*report*/) {}
  // With a queue (MissionOptions::queue): after finished(), the run goes on with the next request
  // (taken from the queue, or the urgent one that set the last aside), before its accepted().
  virtual void next_request(const QueuedRequest& /*request*/) {}
  // A waiting request was folded into the running one (it left the queue): the goal is now
  // `goal_pddl`; `why` says what it saves ("a plan of 95 s instead of 150 s").
  virtual void merged(const QueuedRequest& /*request*/, std::string_view /*goal_pddl*/, std::string_view /*why*/) {}
  // The running request is set aside for an urgent one (it goes back to the front of the queue
  // when it was not done; finished() follows with its report).
  virtual void preempted(const QueuedRequest& /*urgent*/) {}
};

class MissionRun;

class Mission {
 public:
  // Loads `robot_dir`/domain.pddl, handlers.yaml and world.yaml. Throws InputError for a bad file.
  Mission(const std::string& robot_dir, MissionOptions options);
  ~Mission();
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  const world::World& world() const;

  // Goals that make sense in this world, as requests the person could pick: bring each item to
  // the person, hand it over, put it in each other scene.
  std::vector<std::string> suggested_goals() const;
  // The same goals as the person is offered them, in the package's words (requests.yaml's
  // summary and confirm with words.yaml's names): "Put it on the kitchen table".
  struct Offered {
    std::string request;  // as suggested_goals() gives it
    std::string label;    // the choice
    std::string confirm;  // said back before it starts
  };
  std::vector<Offered> offered_goals() const;

  // Throws InputError (field "goal") when the goal does not parse or names unknown things.
  // `id`: the request's id when it comes with a queue (MissionOptions::queue), for the observers.
  // With a queue the run goes on with the queued requests: the report is the last one's (each
  // request's reaches finished()).
  MissionReport run(std::string_view goal, MissionObserver& observer, int id = 0);

  // What a request is, without running it: in the person's words, and whether requests.yaml
  // marks it urgent. Throws InputError as run() does.
  struct Read {
    std::string said;
    bool urgent = false;
  };
  Read read_request(std::string_view goal) const;

  // Thread-safe and async-signal-safe (it only sets a flag): at the next tick the running mission
  // receives the robot description's emergency event, and the scenario's AllStates block stops
  // every component.
  void emergency_stop();

 private:
  friend class MissionRun;  // one run (mission_run.hpp) works on what the mission holds
  struct Impl;              // mission_impl.hpp
  std::unique_ptr<Impl> impl_;
};

}  // namespace midas::supervisor
