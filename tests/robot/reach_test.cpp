// The arm's reach: an item may lie farther from its waypoint than the arm reaches. The base's
// `approach` verb drives it closer (the shortest way, 0 m when the item is within reach), the arm
// refuses to reach for an item beyond its reach, and the scenario's two-stage
// arm-position-in-front-of-object does both; an item the base cannot get close enough to fails
// the run with a reason naming it.
#include <gtest/gtest.h>

#include <cmath>

#include "pddl/parser.hpp"
#include "planner/planner.hpp"
#include "scenario_run.hpp"
#include "world/connectivity.hpp"
#include "world/world_file.hpp"
#include "../support/sam_facts.hpp"
#include "../support/sam_problem.hpp"

namespace midas::robot {
namespace {

using testing::Bench;
using testing::ScenarioRun;
using testing::ms;
using testing::seconds;
using testing::to_seconds;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
std::string final_state(const exec::RunResult& r) { return r.agents.empty() ? "" : r.agents.front().state; }

// The corridor with the migralgine `ahead` metres in front of the base standing at pt2 (3, 1).
world::World far_pill(double ahead) {
  world::World w = testing::corridor();
  w.items[0].at = world::Point3{ahead, 0.05, 0.75};
  return w;
}

// The corridor with a table against its north wall, x 3.5..4.5 m, y 1.3..1.9 m, and the
// migralgine lying on its far side, at (4, 1.85): no free place of the inflated grid is within
// reach of it.
world::World pill_across_the_table() {
  world::World w = testing::corridor();
  for (int row = 1; row <= 6; ++row)
    for (int col = 35; col <= 44; ++col) w.map.occupied[static_cast<std::size_t>(row) * w.map.width + col] = 1;
  w.items[0].at = world::Point3{1.0, 0.85, 0.75};
  return w;
}

std::uint64_t approach(Bench& b, const std::string& item) { return b.robot.send("base", "approach", {{"object", item}}); }
double number(const Event& e, const char* field) { return std::get<double>(e.fields.at(field)); }
std::string text(const Event& e, const char* field) { return std::get<std::string>(e.fields.at(field)); }

void drive_to_pt2(Bench& b) {
  b.robot.send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
}

// --- The simulated base and arm

TEST(Reach, ItemsLieWhereTheirApproachPoseSaysUnlessTheWorldFileSaysOtherwise) {
  Bench near;
  // (3, 1) + 0.70 m ahead, 0.05 m left.
  ASSERT_TRUE(near.robot.world().item("migralgine")->at.has_value());
  EXPECT_NEAR(near.robot.world().item("migralgine")->at->x, 3.70, 1e-9);
  EXPECT_NEAR(near.robot.world().item("migralgine")->at->y, 1.05, 1e-9);
  Bench far(far_pill(1.5));
  EXPECT_NEAR(far.robot.world().item("migralgine")->at->x, 4.5, 1e-9);
}

TEST(Reach, AnItemWithinReachIsApproachedWithoutMoving) {
  Bench b;
  drive_to_pt2(b);
  double driven = b.robot.world().distance_driven_m;
  std::uint64_t id = approach(b, "migralgine");
  Duration sent = b.now;
  ASSERT_TRUE(b.run_until("Base_ApproachFulfilled", ms(20)));
  EXPECT_EQ(b.last().request_id, id);
  EXPECT_EQ(b.last_at(), sent + ms(10));  // answered at the next tick
  EXPECT_EQ(number(b.last(), "distance_m"), 0.0);
  EXPECT_EQ(text(b.last(), "object"), "migralgine");
  EXPECT_EQ(b.robot.world().distance_driven_m, driven);
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt2");
}

TEST(Reach, TheArmRefusesAnItemBeyondItsReach) {
  Bench b(far_pill(1.5));
  drive_to_pt2(b);
  const world::ArmPose& grasp = b.world.items[0].approach;
  b.robot.send("arm", "move", {{"position", grasp.position}, {"rotation", grasp.rotation}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFailed", ms(20)));
  EXPECT_EQ(b.reason(), "the migralgine is out of the arm's reach: it lies 1.50 m from the base, the arm reaches 0.80 m");
  EXPECT_EQ(b.robot.world().arm_position, b.world.robot.arm.start_pose()->position);  // it did not move
}

TEST(Reach, TheBaseDrivesCloserUntilTheItemIsWithinReachThenTheArmReachesIt) {
  Bench b(far_pill(1.5));
  drive_to_pt2(b);
  double driven = b.robot.world().distance_driven_m;
  Duration sent = b.now;
  approach(b, "migralgine");
  b.run_for(seconds(1));
  EXPECT_GT(b.robot.world().robot_pose.at.x, 3.1);  // on its way, 0.2 m/s
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt2");  // still working from pt2
  ASSERT_TRUE(b.run_until("Base_ApproachFulfilled"));
  // The item at x = 4.5 is within 0.75 m (the reach less the 5 cm margin) from x = 3.75 on: a
  // drive of 0.75 m, a little more along the grid's polyline (8-connected cells of 0.1 m).
  double d = number(b.last(), "distance_m");
  EXPECT_GE(d, 0.74);
  EXPECT_LE(d, 0.80);
  EXPECT_NEAR(to_seconds(b.last_at() - sent), d / 0.2, 0.02);
  EXPECT_NEAR(b.robot.world().distance_driven_m - driven, d, 1e-9);
  ASSERT_TRUE(b.robot.world().item_distance("migralgine").has_value());
  EXPECT_LE(*b.robot.world().item_distance("migralgine"), 0.75 + 1e-9);
  EXPECT_NEAR(b.robot.world().robot_pose.theta, 0.0, 0.1);  // facing the item
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt2");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(mobile-base pt2 abm)"));
  // Now the arm reaches it, and the barrier closes on it.
  const world::ArmPose& grasp = b.world.items[0].approach;
  b.robot.send("gripper", "open", {{"action", std::string("SOPEN_GRIPPER_FULL")}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  b.robot.send("arm", "move", {{"position", grasp.position}, {"rotation", grasp.rotation}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  b.robot.send("arm", "move_until_barrier", {{"object", std::string("migralgine")}, {"max_distance_mm", std::int64_t{150}}});
  ASSERT_TRUE(b.run_until("Manus_OpticalBarrierCrossed"));
}

TEST(Reach, AnItemTheBaseCannotGetCloseEnoughToFailsTheApproachNamingIt) {
  Bench b(pill_across_the_table());
  drive_to_pt2(b);
  world::Point2 before = b.robot.world().robot_pose.at;
  approach(b, "migralgine");
  ASSERT_TRUE(b.run_until("Base_ApproachFailed", ms(20)));
  EXPECT_TRUE(contains(b.reason(), "the migralgine is out of reach: the table blocks the base ")) << b.reason();
  EXPECT_TRUE(contains(b.reason(), " m short (it gets no closer than ")) << b.reason();
  EXPECT_EQ(text(b.last(), "object"), "migralgine");
  EXPECT_EQ(b.robot.world().robot_pose.at, before);  // known at once: it did not move
}

TEST(Reach, AForbiddenZoneInTheWayIsNamed) {
  world::World w = far_pill(2.0);  // at x = 5
  w.forbidden.push_back({"spill", {{{4.0, 0.0}, {6.0, 0.0}, {6.0, 2.0}, {4.0, 2.0}}}, {}});
  Bench b(w);
  drive_to_pt2(b);
  approach(b, "migralgine");
  ASSERT_TRUE(b.run_until("Base_ApproachFailed", ms(20)));
  // The nearest free cell centre is x = 3.95: 1.05 m from the item, 0.25 m more than the reach.
  EXPECT_TRUE(contains(b.reason(), "the migralgine is out of reach: the forbidden zone spill blocks the base 0.25 m short"))
      << b.reason();
}

TEST(Reach, ApproachingWhatLiesNowhereFails) {
  Bench b;
  approach(b, "aspirin");
  ASSERT_TRUE(b.run_until("Base_ApproachFailed", ms(20)));
  EXPECT_EQ(b.reason(), "unknown item aspirin");
  EXPECT_THROW(b.robot.send("base", "approach", {}), CommandError);  // no object: refused at once
}

TEST(Reach, StopEndsAnApproachWithoutAnEvent) {
  Bench b(far_pill(1.5));
  drive_to_pt2(b);
  approach(b, "migralgine");
  b.run_for(seconds(1));
  b.robot.send("base", "stop");
  std::size_t events = b.received.size();
  b.run_for(seconds(5));
  EXPECT_EQ(b.received.size(), events);
  EXPECT_FALSE(b.robot.base().busy());
  EXPECT_LT(b.robot.world().robot_pose.at.x, 3.3);
}

TEST(Reach, AnItemPutDownLiesWhereTheGripperLetsItGo) {
  Bench b;
  drive_to_pt2(b);
  SimWorld& w = b.robot.world();
  w.grip("migralgine");
  EXPECT_FALSE(w.item("migralgine")->at.has_value());
  EXPECT_FALSE(w.item_distance("migralgine").has_value());
  w.put_at_waypoint("migralgine", "pt2", w.gripper_point());
  // The arm at rest, 0.2 m ahead of the base at (3, 1).
  EXPECT_NEAR(w.item("migralgine")->at->x, 3.2, 1e-9);
  EXPECT_NEAR(*w.item_distance("migralgine"), 0.2, 1e-9);
  w.put_in_scene("migralgine", "table");  // nobody says where: where its approach pose reaches
  EXPECT_NEAR(w.item("migralgine")->at->x, 3.7, 1e-9);
}

TEST(Reach, AnItemHeldFromTheStartIsInTheGripper) {
  world::World w = testing::corridor();
  w.robot.holding = "migralgine";
  w.items[0].scene.clear();
  w.items[0].waypoint.clear();
  Bench b(w);
  EXPECT_EQ(b.robot.world().held, "migralgine");
  EXPECT_EQ(b.robot.world().where("migralgine"), "in the gripper");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(clamp-holds migralgine)"));
}

// --- The scenario: arm-position-in-front-of-object approaches, then reaches

const Event* last_event(const SimRobot& robot, const std::string& name) {
  const Event* found = nullptr;
  for (const LoggedEvent& e : robot.events())
    if (e.event.name == name) found = &e.event;
  return found;
}

TEST(ReachScenario, TheBaseApproachesAnItemOutOfReachAndThePlanReachesItsGoal) {
  ScenarioRun run(testing::table2_plan(), {}, far_pill(1.5));
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report();
  EXPECT_EQ(final_state(r), "PlanCompleted") << run.observer.failure_report();
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(position migralgine pt5)")) << run.robot.world().where("migralgine");
  EXPECT_EQ(run.robot.world().robot_waypoint, "pt5");
  const Event* closer = last_event(run.robot, "Base_ApproachFulfilled");
  ASSERT_NE(closer, nullptr);
  EXPECT_GE(number(*closer, "distance_m"), 0.74);
  EXPECT_LE(number(*closer, "distance_m"), 0.80);
  // Distance driven: every drive and the approach. (Along the corridor they add up to its 8 m.)
  double moves = 0;
  for (const LoggedEvent& e : run.robot.events())
    if (e.event.name == "Base_MoveFulfilled" || e.event.name == "Base_ApproachFulfilled")
      moves += number(e.event, "distance_m");
  EXPECT_NEAR(run.robot.world().distance_driven_m, moves, 1e-6);
  // The approach's state, then the arm's, in the step's order.
  std::vector<std::string> states;
  for (const auto& v : run.observer.visits()) states.push_back(v.state);
  auto first = std::find(states.begin(), states.end(), "arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2");
  ASSERT_NE(first, states.end());
  ASSERT_NE(first + 1, states.end());
  EXPECT_EQ(*(first + 1), "arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]");
}

TEST(ReachScenario, AnItemThatCannotBeApproachedFailsTheRunNamingIt) {
  ScenarioRun run(testing::table2_plan(), {}, pill_across_the_table());
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report();
  EXPECT_TRUE(contains(report, "failed in state 'arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2'"))
      << report;
  EXPECT_TRUE(contains(report, "Base_ApproachFailed: \"the migralgine is out of reach: the table blocks the base")) << report;
  EXPECT_EQ(run.robot.world().where("migralgine"), "in the table (at pt2)");
  EXPECT_FALSE(run.robot.base().busy());
  EXPECT_FALSE(run.robot.arm().busy());
}

// Without the approach stage (a library of one state per operator, as before), the arm refuses.
TEST(ReachScenario, WithoutTheApproachTheArmsMoveFails) {
  world::World w = far_pill(1.5);
  world::RoutePlanner planner(w);
  SimRobot robot(::midas::testing::sam_robot(), w, planner);
  RunObserver observer(robot);
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  testing::register_sam(handlers, robot);
  std::string file = testing::example("handlers.yaml");
  std::string yaml = read_file(file);
  std::size_t from = yaml.find("      - name: approach\n");
  std::size_t to = yaml.find("      - name: arm\n", from);
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  yaml.erase(from, to - from);  // a single stage left, still in `stages`
  translate::HandlerLibrary lib = translate::read_handler_library(yaml, file);
  ASSERT_EQ(lib.find("arm-position-in-front-of-object")->stages.size(), 1u);
  scenario::Scenario sc = translate::translate(testing::table2_plan(), lib, "plan");
  exec::CompiledScenario compiled = exec::compile(sc, handlers);
  exec::ExecOptions options;
  options.max_ticks = 200000;
  options.observers = {&observer};
  exec::Executor executor(compiled, options);
  robot.connect(executor);
  while (executor.step()) robot.advance(executor.now());
  std::string report = observer.failure_report(executor.result());
  EXPECT_TRUE(contains(report, "Manus_ArmCommandFailed: \"the migralgine is out of the arm's reach: it lies 1.50 m"))
      << report;
}

// --- The example flat: the book lies deep on the bedroom shelf, out of reach from pt6.

world::World flat() { return world::load_world(testing::example("world.yaml")); }

plan::Plan plan_for(const world::World& w, const std::string& request) {
  std::string domain_file = testing::example("domain.pddl");
  pddl::Domain domain = pddl::parse_domain(read_file(domain_file), domain_file);
  pddl::Problem problem = midas::testing::sam_problem(w, request);
  planner::PlannerResult r = planner::solve(domain, problem, {});
  EXPECT_EQ(r.outcome, planner::SearchOutcome::PlanFound) << request;
  return r.plan;
}

TEST(ReachFlat, TheBaseMovesCloserToTheBookDeepOnTheShelf) {
  world::World w = flat();
  ASSERT_TRUE(w.item("book")->at.has_value());
  ScenarioRun run(plan_for(w, "put the book on the table"), {}, w);
  exec::RunResult r = run.run();
  ASSERT_TRUE(r.all_final()) << run.observer.failure_report(r);
  EXPECT_EQ(final_state(r), "PlanCompleted");
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(in-scene book table)"));
  EXPECT_TRUE(midas::testing::holds(run.robot.world(), "(position book pt2)"));
  const Event* closer = nullptr;
  double moves = 0;
  for (const LoggedEvent& e : run.robot.events()) {
    if (e.event.name == "Base_ApproachFulfilled" && text(e.event, "object") == "book") closer = &e.event;
    if (e.event.name == "Base_MoveFulfilled" || e.event.name == "Base_ApproachFulfilled")
      moves += number(e.event, "distance_m");
  }
  ASSERT_NE(closer, nullptr);
  // 0.95 m ahead of pt6: within 0.75 m from 0.2 m closer on; the shelf stops the base at 0.3 m.
  EXPECT_GT(number(*closer, "distance_m"), 0.19);
  EXPECT_LT(number(*closer, "distance_m"), 0.3);
  EXPECT_NEAR(run.robot.world().distance_driven_m, moves, 1e-6);
}

TEST(ReachFlat, ABookTooDeepOnTheShelfIsOutOfReach) {
  world::World w = flat();
  for (world::Item& it : w.items)
    if (it.name == "book") it.at = world::Point3{1.3, 0.0, 0.85};  // in the wall behind the shelf
  ScenarioRun run(plan_for(w, "put the book on the table"), {}, w);
  exec::RunResult r = run.run();
  EXPECT_EQ(final_state(r), "PlanFailed");
  std::string report = run.observer.failure_report(r);
  EXPECT_TRUE(contains(report, "failed in state 'arm-position-in-front-of-object book")) << report;
  EXPECT_TRUE(contains(report, "Base_ApproachFailed: \"the book is out of reach: the shelf blocks the base")) << report;
  EXPECT_EQ(run.robot.world().where("book"), "in the shelf (at pt6)");
}

// The seed's migralgine is within reach: its run is as before, bar one tick for the 0 m approach.
TEST(ReachFlat, TheSeedsMigralgineNeedsNoApproach) {
  world::World w = flat();
  ScenarioRun run(plan_for(w, "bring migralgine to the person"), {}, w);
  exec::RunResult r = run.run();
  ASSERT_EQ(final_state(r), "PlanCompleted") << run.observer.failure_report(r);
  const Event* closer = last_event(run.robot, "Base_ApproachFulfilled");
  ASSERT_NE(closer, nullptr);
  EXPECT_EQ(number(*closer, "distance_m"), 0.0);
}

}  // namespace
}  // namespace midas::robot
