// Plan, translate, execute with the simulated robot, and check the final world; then the same
// run with each fault: it must end in PlanFailed with a report naming the state and the cause,
// and the robot stopped.
#include <gtest/gtest.h>

#include <thread>

#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "scenario_run.hpp"
#include "../support/sam_facts.hpp"

namespace midas::robot {
namespace {

using testing::ScenarioRun;
using testing::table2_plan;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string final_state(const exec::RunResult& r) { return r.agents.empty() ? "" : r.agents.front().state; }

void expect_stopped(ScenarioRun& run) {
  EXPECT_FALSE(run.robot.base().busy());
  EXPECT_FALSE(run.robot.arm().busy());
}

TEST(EndToEnd, TheTable2PlanBringsTheMigralgineToPt5) {
  ScenarioRun run(table2_plan());
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  EXPECT_EQ(final_state(r), "PlanCompleted");
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(position migralgine pt5)")) << run.robot.world().where("migralgine");
  EXPECT_EQ(run.robot.world().where("migralgine"), "at pt5");
  EXPECT_EQ(run.robot.world().robot_waypoint, "pt5");
  EXPECT_NEAR(run.robot.world().distance_driven_m, 8.0, 1e-6);
  EXPECT_EQ(run.observer.failure_report(), "");
  // Every step's state was entered, in plan order: 14 steps, the second stage of
  // arm-position-in-front-of-object (the base's approach is the first), PlanCompleted.
  EXPECT_EQ(run.observer.visits().size(), 14u + 1u + 1u);
  // The person's screen got the library's messages, in order, ending with "Task done".
  const auto& lines = run.robot.display().lines();
  ASSERT_GE(lines.size(), 3u);
  bool looking = false, dropped = false;
  for (const auto& l : lines) {
    looking = looking || l.text == "Looking for the migralgine on the table";
    dropped = dropped || l.text == "I have put the migralgine down here";
  }
  EXPECT_TRUE(looking);
  EXPECT_TRUE(dropped);
  EXPECT_TRUE(lines[lines.size() - 2].text == "Task done") << lines[lines.size() - 2].text;
  EXPECT_EQ(lines.back().text.rfind("agent ", 0), 0u);  // DisplayAgentStatus's line
}

// Given the person's words, the display shows its lines in them; the agent status stays the
// engineer's.
TEST(EndToEnd, TheDisplayShowsThePersonsWordsWhenGivenThem) {
  ScenarioRun run(table2_plan());
  run.observer.say_with([](std::string_view text) {
    std::string out(text);
    if (auto at = out.find("migralgine"); at != std::string::npos) out.replace(at, 10, "the tablets");
    return out;
  });
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  const auto& lines = run.robot.display().lines();
  bool looking = false, status = false;
  for (const auto& l : lines) {
    looking = looking || l.text == "Looking for the the tablets on the table";
    status = status || (l.text.rfind("agent ", 0) == 0 && contains(l.text, "migralgine"));
    EXPECT_FALSE(contains(l.text, "migralgine") && l.text.rfind("agent ", 0) != 0) << l.text;
  }
  EXPECT_TRUE(looking);
  EXPECT_TRUE(status);
  // Driving 8 m at 0.2 m/s is 40 s of the run.
  EXPECT_GT(std::chrono::duration<double>(r.time).count(), 40.0);
}

TEST(EndToEnd, PlanTheProblemThenCarryItOut) {
  std::string domain_file = testing::example("domain.pddl"), problem_file = testing::example("problem.pddl");
  pddl::Domain domain = pddl::parse_domain(read_file(domain_file), domain_file);
  pddl::Problem problem = pddl::parse_problem(domain, read_file(problem_file), problem_file);
  planner::PlannerResult planned = planner::solve(domain, problem, {});
  ASSERT_EQ(planned.outcome, planner::SearchOutcome::PlanFound);
  ScenarioRun run(planned.plan);
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  EXPECT_EQ(final_state(r), "PlanCompleted");
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(position migralgine pt5)")) << run.robot.world().where("migralgine");
}

// The extended domain's hand-over: the planner chooses it for the goal (person-holds migralgine).
TEST(EndToEnd, HandTheMigralgineToThePerson) {
  std::string domain_file = testing::example("domain.pddl"), problem_file = testing::example("problem.pddl");
  std::string text = read_file(problem_file);
  std::string goal = "(:goal (position migralgine pt5))";
  ASSERT_NE(text.find(goal), std::string::npos);
  text.replace(text.find(goal), goal.size(), "(:goal (person-holds migralgine))");
  pddl::Domain domain = pddl::parse_domain(read_file(domain_file), domain_file);
  pddl::Problem problem = pddl::parse_problem(domain, text, "hand-over.pddl");
  planner::PlannerResult planned = planner::solve(domain, problem, {});
  ASSERT_EQ(planned.outcome, planner::SearchOutcome::PlanFound);
  ScenarioRun run(planned.plan);
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  EXPECT_EQ(final_state(r), "PlanCompleted");
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(person-holds migralgine)")) << run.robot.world().where("migralgine");
  EXPECT_EQ(run.robot.world().where("migralgine"), "with the person");
}

// Grasp the migralgine (the first eight steps of Table 2), then put it back on the table.
TEST(EndToEnd, PutTheMigralgineBackOnTheTable) {
  plan::Plan plan = table2_plan();
  plan.steps.resize(8);
  std::string more =
      "0: (arm-position-in-front-of-scene table ptr2 rotr2 ptr1 rotr1 pt2 abm) [1]\n"
      "1: (place-object-in-scene migralgine table pt2 abm ptr1 rotr1) [1]\n";
  for (plan::PlanStep step : plan::read_plan(more, "more.plan").steps) plan.steps.push_back(step);
  ScenarioRun run(plan);
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  EXPECT_EQ(final_state(r), "PlanCompleted");
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(in-scene migralgine table)"));
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(clamp-open)"));
  EXPECT_EQ(run.robot.display().lines()[run.robot.display().lines().size() - 3].text, "The migralgine is on the table");
}

// A camera of one's own in place of the simulated one: it always sees the object, at once. With
// object-missing the simulated camera would fail; this one lets the run go on to the barrier.
class TrustingCamera : public Component {
 public:
  explicit TrustingCamera(EventSink sink, std::string name = "camera") : Component(std::move(name), std::move(sink)) {}
  bool busy() const override { return pending_ != 0; }
  int commands = 0;

 protected:
  void on_command(const Command& c) override {
    ++commands;
    pending_ = c.request_id;
  }
  void on_advance(Duration) override {
    if (pending_) emit({"Camera_ObjectRecognized", {}, std::exchange(pending_, 0)});
  }

 private:
  std::uint64_t pending_ = 0;
};

TEST(EndToEnd, AComponentCanBeReplaced) {
  ScenarioRun run(table2_plan(), {"object-missing=migralgine"});
  auto camera = std::make_unique<TrustingCamera>(run.robot.sink());
  TrustingCamera* mine = camera.get();
  run.robot.replace(std::move(camera));
  exec::RunResult r = run.run();
  EXPECT_EQ(mine->commands, 1);
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'blindly-move-gripper-towards-object")) << report;
  EXPECT_TRUE(contains(report, "the migralgine is not there")) << report;
  EXPECT_THROW(run.robot.replace(std::make_unique<TrustingCamera>(run.robot.sink(), "wheels")), CommandError);
}

TEST(EndToEnd, ADoorClosedOnTheWayStopsTheBaseAndFailsTheMove) {
  ScenarioRun run(table2_plan(), {"door-closed=hall@50.5"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'move-mobile-base pt3 pt4 ptrt rotrt abm'")) << report;
  EXPECT_TRUE(contains(report, "Base_MoveFailed: \"the door hall is closed on the route to pt4")) << report;
  EXPECT_TRUE(contains(report, "fault door-closed=hall@50.5 took effect at 50.500 s")) << report;
  auto failures = run.observer.failures();
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0].state, "move-mobile-base pt3 pt4 ptrt rotrt abm");
  EXPECT_TRUE(failures[0].cause.rfind("Base_MoveFailed: ", 0) == 0) << failures[0].cause;
  EXPECT_LT(run.robot.world().robot_pose.at.x, 5.6);
  EXPECT_EQ(run.robot.world().where("migralgine"), "in the gripper");
  expect_stopped(run);
}

// Closed before the move, but the robot does not know it: the base drives up to it and stops.
TEST(EndToEnd, ADoorClosedBeforeTheMoveIsFoundInFrontOfIt) {
  ScenarioRun run(table2_plan(), {"door-closed=hall"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "'move-mobile-base pt3 pt4 ptrt rotrt abm'")) << report;
  EXPECT_TRUE(contains(report, "the door hall is closed on the route to pt4")) << report;
  EXPECT_EQ(run.robot.world().robot_waypoint, "");
  EXPECT_LE(run.robot.world().robot_pose.at.x, 5.6);  // in front of the door (its edge at 5.9)
}

TEST(EndToEnd, TheArmFails) {
  ScenarioRun run(table2_plan(), {"arm-fails"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'arm-position-for-transportation ptr3 rotr3 ptrt rotrt'")) << report;
  EXPECT_TRUE(contains(report, "Manus_ArmCommandFailed: \"fault arm-fails: the arm failed\"")) << report;
  expect_stopped(run);
}

TEST(EndToEnd, TheObjectIsMissing) {
  ScenarioRun run(table2_plan(), {"object-missing=migralgine"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'choose-object-in-scene table migralgine ptr1 rotr1'")) << report;
  EXPECT_TRUE(contains(report, "Camera_ObjectNotFound: \"the migralgine is not in the table\"")) << report;
  expect_stopped(run);
}

TEST(EndToEnd, ASilentCameraEndsInTheStatesTimeOut) {
  ScenarioRun run(table2_plan(), {"silent=camera"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'choose-object-in-scene table migralgine ptr1 rotr1'")) << report;
  EXPECT_TRUE(contains(report, "time-out in the state: no answer to camera.recognize(object=migralgine, scene=table)"))
      << report;
  // The library's time-out for choose-object-in-scene is 60 s.
  const auto& v = run.observer.visits();
  ASSERT_GE(v.size(), 2u);
  EXPECT_NEAR(std::chrono::duration<double>(v.back().at - v[v.size() - 2].at).count(), 60.0, 0.02);
}

TEST(EndToEnd, TheEmergencyStopStopsTheBaseWithinATick) {
  ScenarioRun run(table2_plan(), {"emergency-stop@6"});
  double x_at_press = -1;
  run.after_tick = [&] {
    if (x_at_press < 0 && !run.robot.events().empty() && run.robot.events().back().event.name == "User_EmergencyStop")
      x_at_press = run.robot.world().robot_pose.at.x;
  };
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'move-mobile-base pt1 pt2 ptrt rotrt abm'")) << report;
  EXPECT_TRUE(contains(report, "User_EmergencyStop")) << report;
  ASSERT_GT(x_at_press, 1.0);  // it was driving
  // The event reaches the scenario at the next tick, whose AllStates block stops the base before
  // the robot advances again.
  EXPECT_EQ(run.robot.world().robot_pose.at.x, x_at_press);
  expect_stopped(run);
}

TEST(EndToEnd, TheEmergencyStopStopsTheArmWithinATick) {
  ScenarioRun run(table2_plan(), {"emergency-stop@1"});
  world::Point3 at_press{-1, -1, -1};
  run.after_tick = [&] {
    if (at_press.x < 0 && !run.robot.events().empty() && run.robot.events().back().event.name == "User_EmergencyStop")
      at_press = run.robot.world().arm_xyz;
  };
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  EXPECT_TRUE(contains(run.observer.failure_report(), "failed in state 'arm-position-for-transportation")) << run.observer.failure_report();
  EXPECT_GT(at_press.z, run.world.robot.arm.start_pose()->xyz.z);  // it was moving up to the transport pose
  EXPECT_EQ(run.robot.world().arm_xyz.z, at_press.z);
  EXPECT_EQ(run.robot.world().arm_position, "");  // between poses
  expect_stopped(run);
}

TEST(EndToEnd, ARunCutShortSaysWhereTheAgentWas) {
  ScenarioRun run(table2_plan());
  run.executor = nullptr;
  exec::ExecOptions options;
  options.max_ticks = 500;  // 5 s: driving to the table
  options.observers = {&run.observer};
  run.executor = std::make_unique<exec::Executor>(run.compiled, options);
  run.robot.connect(*run.executor);
  exec::RunResult r = run.run();
  EXPECT_EQ(r.reason, exec::EndReason::TickLimit);
  std::string report = run.observer.failure_report(r);
  EXPECT_TRUE(contains(report, "was still in state 'move-mobile-base pt1 pt2 ptrt rotrt abm' when the run ended at 5.000 s"))
      << report;
}

// The person's stop button, pressed from another thread.
TEST(EndToEnd, TheStopButtonEndsTheRun) {
  ScenarioRun run(table2_plan());
  run.after_tick = [&] {
    if (run.executor->tick() == 300) std::thread([&] { run.robot.press_emergency_stop(); }).join();
  };
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  EXPECT_TRUE(contains(run.observer.failure_report(), "User_EmergencyStop")) << run.observer.failure_report();
  expect_stopped(run);
}

TEST(EndToEnd, AdvanceSaysWhenTheWorldChanged) {
  ScenarioRun run(table2_plan());
  std::size_t changed = 0, ticks = 0;
  while (run.executor->step()) {
    changed += run.robot.advance(run.executor->now());
    ++ticks;
  }
  EXPECT_GT(changed, 7000u);  // the robot moves most of the time
  EXPECT_LT(changed, ticks);  // but not while the camera looks or the scenario waits a tick
}

TEST(EndToEnd, TheBumperStopsTheRun) {
  ScenarioRun run(table2_plan(), {"bumper@6"});
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "Base_BumperPressed")) << report;
  expect_stopped(run);
}

}  // namespace
}  // namespace midas::robot
