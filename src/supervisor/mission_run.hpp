#pragma once
// One run of a mission (Mission::run): the loop of docs/supervisor.md. Plan from the robot's
// actual situation and the belief, carry the plan out, tell why it ended, learn from that, plan
// again. One object per run; it lives on the mission's thread.
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "exec/executor.hpp"
#include "planner/planner.hpp"
#include "robot/robot_link.hpp"
#include "robot/sim_robot.hpp"
#include "supervisor/belief.hpp"
#include "supervisor/mission_impl.hpp"

namespace midas::supervisor {

// Why one attempt (one plan carried out) ended, in the order they are told apart.
enum class AttemptEnd {
  GoalReached,   // the goal holds in the world
  Stopped,       // emergency stop, the broker lost, the time limit: no replan
  WorldChanged,  // a door sensor's report broke the rest of the plan while a drive ran: it stopped
  Refused,       // an action's preconditions no longer held when it was to start
  ActionFailed,  // a component answered with a failure (an event robot.yaml marks `failure: true`)
  GoalMissed,    // every action was carried out, yet part of the goal does not hold in the world
  Unexplained,   // the run ended otherwise: a time-out, a silent component
};

class MissionRun {
 public:
  MissionRun(Mission::Impl& mission, std::string_view goal, MissionObserver& observer, int id = 0);
  MissionRun(const MissionRun&) = delete;
  MissionRun& operator=(const MissionRun&) = delete;
  MissionReport run();

 private:
  using Clock = std::chrono::steady_clock;
  struct Attempt {
    MissionPlan plan;
    planner::PlannerResult solved;
    pddl::Problem problem;
  };
  // How one attempt's execution went.
  struct Execution {
    exec::RunResult result;
    std::string interrupted;   // a world change broke the plan while an action ran (the drive stopped)
    std::string changed;       // the last world change observed during the plan, in words
    bool refused = false;      // an action was refused at its entry
    std::string refused_state;
    std::vector<std::string> facts;  // the plan's state at the end, as followed (PlanProgress)
    std::size_t first_event = 0;     // the robot's first event of this attempt
    std::string failure_report;      // robot::RunObserver::failure_report()
    std::string last_state;          // the last plan state visited (not PlanFailed/PlanCompleted)
  };
  struct Following;  // the plan as it is carried out (execute's)

  // One request, from its first plan to its report (the loop of docs/supervisor.md).
  MissionReport serve();
  // The next request of the run starts (its goal read, a new report); false when it cannot be
  // read (its report, refused, has gone to the observers).
  bool begin_next(const QueuedRequest& next);
  Attempt plan_from(const PlanningState& st) const { return plan_from(st, goal_.goal); }
  // `weighing`: a plan only weighed (a merge), abandoned as soon as the emergency stop is pressed.
  Attempt plan_from(const PlanningState& st, const std::string& goal, bool weighing = false) const;
  // A waiting request folded into the running goal when the plan of both from here costs less
  // than the rest of this one and then the other's plan from where it ends; returns then the
  // reason to refuse the rest, else "". Each waiting request is weighed once, between actions.
  std::string merge_with(const QueuedRequest& q, Following& f);
  // An urgent request waits: the running one is set aside (the drive stopped at once, another
  // action let finish and the next refused).
  void take_urgent(Following& f, exec::Executor& executor);
  // The request set aside for an urgent one: the arm to its safe pose, the report, the request
  // back at the front of the queue.
  MissionReport set_aside();
  PlanningState next_state() const;
  // The facts the binding gives for a state (as "(pred obj ...)").
  std::set<std::string> bound_facts(const PlanningState& st) const;
  // The world as the robot finds it now (every item where it is): the goal is checked there.
  std::set<std::string> world_facts() const;
  // Fills the report's outcome and cause; returns the door worth waiting for ("" for none).
  std::string report_no_plan(const Attempt& a, const PlanningState& st, int attempt);
  void announce(const Attempt& a, int attempt);
  Execution execute(const Attempt& a, int attempt);
  void take_door_news(Following& f, exec::Executor& executor);
  std::string shorter_plan(Following& f) const;
  AttemptEnd ending(const Attempt& a, const Execution& x);  // also fills unmet_
  // The goal's literals that do not hold at the end of an attempt, as "(pred obj ...)" ("not ..." when negated).
  std::vector<std::string> unmet_goal(const Attempt& a, const Execution& x) const;
  bool emergency_pressed(const Execution& x) const;
  void record(AttemptEnd end, const Execution& x);
  std::optional<std::string> lesson(AttemptEnd end, const Execution& x);
  bool replan_limit_reached(const std::string& reason);
  void start_replan(int attempt, const std::string& reason);  // the report's next Replan
  // The arm to robot.yaml's return_to_pose: when it stopped between poses, or `always`.
  void return_to_pose(bool always = false);
  void stop_drive();
  struct Explanation {
    std::string text;  // "the kitchen door is closed and I cannot open it"; "" when none is found
    std::string door;  // the closed door that, open, would let a plan through
  };
  Explanation explain(const PlanningState& st) const;
  std::optional<std::string> wait_for_door(const std::string& door);
  void tell(const std::string& text);
  bool display_alive() const;  // the description's display has not died (robot/robot_link.hpp)
  void report_dead();          // names the dead components in the report (finish())
  void mark_observed();
  bool link_lost() const;
  MissionReport finish();

  Mission::Impl& m_;
  std::string goal_text_;
  MissionObserver& observer_;
  Clock::time_point t0_;
  MissionReport report_;
  package::Understood goal_;  // the request as read: its PDDL goal and problem name
  Belief belief_;
  // The robot, as the mission's options give it (simulated in this process, or behind a broker).
  std::unique_ptr<robot::RobotLink> link_;
  robot::CommandPort* robot_ = nullptr;

  exec::Executor* current_ = nullptr;
  std::optional<Clock::time_point> observed_;  // wall time of the last observation that mattered
  double observed_cpu_ = 0;                     // and the thread's CPU time then
  std::vector<robot::Event> home_news_;         // door sensors' reports, handled after the tick
  Duration offset_{0};  // the simulated time before the current attempt
  std::string last_waypoint_;
  bool executed_ = false;
  // What the actions done taught the robot that the world model does not record (the camera
  // recognised the chosen item), kept across a replan that no failure caused.
  std::vector<std::string> carried_;
  std::vector<std::string> unmet_;  // the goal literals that did not hold at the end of the last attempt
  std::vector<std::string> unshown_;  // messages for a display that had died

  // Requests while busy (MissionOptions::queue).
  RequestQueue* queue_ = nullptr;
  QueuedRequest request_;                // the running one
  std::optional<QueuedRequest> urgent_;  // taken from the queue: it sets the running one aside
  std::vector<QueuedRequest> merged_;    // folded into the running one
  int weighed_ = 0;                      // the last queued id weighed for a merge
  bool goal_changed_ = false;            // the last attempt ended for a merge: no replan counted
  int plans_run_ = 0;                    // plans executed in this run (each its own trace file)
};

}  // namespace midas::supervisor
