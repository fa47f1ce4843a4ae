// The simulated components on the simulated clock: what each command does to the ground truth,
// which event answers it and when.
#include <gtest/gtest.h>

#include <set>

#include "corridor.hpp"
#include "../support/sam_facts.hpp"

namespace midas::robot {
namespace {

using testing::Bench;
using testing::ms;
using testing::seconds;
using testing::to_seconds;

// Sends a command and runs until its answer named `expected`; fails the test if another answer
// (or none within `limit`) comes.
void expect_answer(Bench& b, Command c, const std::string& expected, Duration limit = std::chrono::seconds(120)) {
  std::uint64_t id = b.robot.send(std::move(c));
  Duration end = b.now + limit;
  std::size_t seen = b.received.size();
  while (b.now < end) {
    b.tick();
    for (; seen < b.received.size(); ++seen) {
      const Event& e = b.received[seen].event;
      if (e.request_id != id) continue;
      ASSERT_EQ(e.name, expected) << event_text(e);
      return;
    }
  }
  FAIL() << "no answer to command #" << id << " within " << to_seconds(limit) << " s";
}

void drive(Bench& b, const std::string& to) {
  expect_answer(b, {"base", "move_to", {{"target", to}, {"heading", std::string("abm")}}, 0}, "Base_MoveFulfilled");
}
void arm_to(Bench& b, const world::ArmPose& p, const std::string& expected = "Manus_ArmCommandFulfilled") {
  expect_answer(b, {"arm", "move", {{"position", p.position}, {"rotation", p.rotation}}, 0}, expected);
}
void gripper(Bench& b, const std::string& verb, const std::string& action,
             const std::string& expected = "Manus_ArmCommandFulfilled") {
  expect_answer(b, {"gripper", verb, {{"action", action}}, 0}, expected);
}
// From the start: to the table, grasp the migralgine, back to the transport pose.
void grasp(Bench& b) {
  arm_to(b, *b.world.robot.arm.pose("transport"));
  drive(b, "pt2");
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  arm_to(b, b.world.items[0].approach);
  expect_answer(b, {"arm", "move_until_barrier", {{"object", std::string("migralgine")}, {"max_distance_mm", std::int64_t{150}}}, 0},
                "Manus_OpticalBarrierCrossed");
  gripper(b, "close", "SCLOSE_GRIPPER_ON_OBJECT");
  arm_to(b, *b.world.robot.arm.pose("transport"));
}

// --- The ground truth

TEST(SimWorld, StartsAsTheWorldSays) {
  Bench b;
  const SimWorld& w = b.robot.world();
  EXPECT_EQ(w.robot_waypoint, "pt1");
  EXPECT_EQ(w.where("migralgine"), "in the table (at pt2)");
  EXPECT_EQ(midas::testing::sam_facts(w), (std::vector<std::string>{"(arm-pose ptr3 rotr3)", "(clamp-empty)", "(in-scene migralgine table)",
                                                       "(mobile-base pt1 abm)", "(not-clamp-open)",
                                                       "(position migralgine pt2)"}));
  EXPECT_TRUE(midas::testing::holds(w, "(position  MIGRALGINE pt2)"));
  EXPECT_FALSE(midas::testing::holds(w, "(position migralgine pt5)"));
}

// --- Base

TEST(SimBase, DrivesAtTheWorldsSpeedAndArrives) {
  Bench b;
  std::uint64_t id = b.robot.send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}});
  b.run_for(seconds(5));
  EXPECT_NEAR(b.robot.world().robot_pose.at.x, 2.0, 0.01);  // 1 m in 5 s at 0.2 m/s
  EXPECT_EQ(b.robot.world().robot_waypoint, "");
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
  EXPECT_EQ(b.last().request_id, id);
  // 2 m at 0.2 m/s, from the tick after the command.
  EXPECT_NEAR(to_seconds(b.last_at()), 10.01, 0.011);
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt2");
  EXPECT_NEAR(b.robot.world().distance_driven_m, 2.0, 1e-6);
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(mobile-base pt2 abm)"));
}

TEST(SimBase, FailsForAnUnknownWaypoint) {
  Bench b;
  b.robot.send("base", "move_to", {{"target", std::string("pt9")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFailed", ms(20)));
  EXPECT_NE(b.reason().find("unknown waypoint pt9"), std::string::npos) << b.reason();
}

// The base routes with the doors its map says are closed: a known closed door leaves no route.
TEST(SimBase, FailsAtOnceWhenNoRouteExists) {
  Bench b;
  b.robot.world().set_door("hall", false);
  b.robot.world().doors_believed_closed.insert("hall");
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFailed", ms(20)));
  EXPECT_NE(b.reason().find("no route"), std::string::npos) << b.reason();
  EXPECT_NE(b.reason().find("door hall closed on the robot's map"), std::string::npos) << b.reason();
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt1");
}

// A door closed that the robot does not know of is found by driving up to it; then it knows.
TEST(SimBase, FindsAnUnknownClosedDoorInFrontOfIt) {
  Bench b;
  b.robot.world().set_door("hall", false);
  EXPECT_TRUE(b.robot.world().doors_believed_closed.empty());
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFailed"));
  EXPECT_EQ(std::get<std::string>(b.last().fields.at("door")), "hall");
  EXPECT_LT(b.robot.world().robot_pose.at.x, 5.6);
  EXPECT_GT(b.robot.world().robot_pose.at.x, 5.5);
  EXPECT_EQ(b.robot.world().doors_believed_closed, (std::set<std::string>{"hall"}));
}

// The arm pushes a door open when the base is within reach of its handle, in its opening time.
TEST(SimArm, OpensADoorWithinReach) {
  world::World w = testing::corridor();
  w.doors[0].opening_time_s = 4;
  Bench b(w);
  b.robot.world().set_door("hall", false);
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFailed"));
  Duration stopped = b.last_at();
  b.robot.send("arm", "open_door", {{"door", std::string("hall")}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  EXPECT_NEAR(to_seconds(b.last_at() - stopped), 4.0, 0.05);
  EXPECT_TRUE(b.robot.world().door_open("hall"));
  EXPECT_TRUE(b.robot.world().doors_believed_closed.empty());
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt5");
}

TEST(SimArm, CannotOpenADoorOutOfReachOrNotOpenable) {
  world::World w = testing::corridor();
  Bench far(w);
  far.robot.world().set_door("hall", false);
  far.robot.send("arm", "open_door", {{"door", std::string("hall")}});
  ASSERT_TRUE(far.run_until("Manus_ArmCommandFailed", ms(20)));
  EXPECT_NE(far.reason().find("out of reach"), std::string::npos) << far.reason();
  EXPECT_FALSE(far.robot.world().door_open("hall"));
  w.doors[0].openable = false;
  w.doors[0].handle_reach_m = 100;
  Bench stuck(w);
  stuck.robot.world().set_door("hall", false);
  stuck.robot.send("arm", "open_door", {{"door", std::string("hall")}});
  ASSERT_TRUE(stuck.run_until("Manus_ArmCommandFailed", ms(20)));
  EXPECT_NE(stuck.reason().find("cannot open the hall"), std::string::npos) << stuck.reason();
  EXPECT_FALSE(stuck.robot.world().door_open("hall"));
}

TEST(SimBase, StopsBeforeADoorThatClosesOnItsRoute) {
  Bench b;
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  b.run_for(seconds(10));
  b.robot.world().set_door("hall", false);
  ASSERT_TRUE(b.run_until("Base_MoveFailed"));
  EXPECT_EQ(std::get<std::string>(b.last().fields.at("door")), "hall");
  double x = b.robot.world().robot_pose.at.x;
  // The door's edge is at 5.9 and the robot's radius 0.3: it stops one check step before.
  EXPECT_LT(x, 5.6);
  EXPECT_GT(x, 5.5);
  EXPECT_NEAR(to_seconds(b.last_at()), (x - 1.0) / 0.2, 0.02);
  b.run_for(seconds(5));
  EXPECT_EQ(b.robot.world().robot_pose.at.x, x);  // and stays there
  EXPECT_FALSE(b.robot.base().busy());
}

TEST(SimBase, ADoorClosingBehindItDoesNotStopIt) {
  Bench b;
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  b.run_for(seconds(30));  // at x = 7, past the door
  b.robot.world().set_door("hall", false);
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt5");
}

// A closed door the route passes within the robot's radius, but not through, does not stop it:
// the base follows the route planner's rule (the centre must not enter a closed door).
TEST(SimBase, ADoorBesideTheRouteDoesNotStopIt) {
  world::World w = testing::corridor();
  w.doors.push_back({"closet", {{{2.9, 1.25}, {3.1, 1.25}, {3.1, 1.9}, {2.9, 1.9}}}, true, {}, {}});
  Bench b(w);
  b.robot.send("base", "move_to", {{"target", std::string("pt3")}, {"heading", std::string("abm")}});
  b.run_for(seconds(2));
  b.robot.world().set_door("closet", false);
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
  EXPECT_EQ(b.robot.world().robot_waypoint, "pt3");
}

TEST(SimBase, ADoorThatReopensInTimeLetsItThrough) {
  Bench b;
  b.robot.send("base", "move_to", {{"target", std::string("pt5")}, {"heading", std::string("abm")}});
  b.run_for(seconds(5));
  b.robot.world().set_door("hall", false);
  b.run_for(seconds(5));
  b.robot.world().set_door("hall", true);
  ASSERT_TRUE(b.run_until("Base_MoveFulfilled"));
  EXPECT_NEAR(to_seconds(b.last_at()), 40.01, 0.011);
}

TEST(SimBase, StopEndsTheMoveWithoutAnEvent) {
  Bench b;
  b.robot.send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}});
  b.run_for(seconds(5));
  b.robot.send("base", "stop");
  double x = b.robot.world().robot_pose.at.x;
  b.run_for(seconds(20));
  EXPECT_TRUE(b.received.empty()) << event_text(b.last());
  EXPECT_EQ(b.robot.world().robot_pose.at.x, x);
  EXPECT_FALSE(b.robot.base().busy());
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(mobile-base pt1 abm)"));  // the nearest waypoint
}

TEST(SimBase, RefusesAMalformedCommand) {
  Bench b;
  EXPECT_THROW(b.robot.send("base", "fly", {}), CommandError);
  EXPECT_THROW(b.robot.send("base", "move_to", {{"target", std::int64_t{3}}}), CommandError);
  EXPECT_THROW(b.robot.send("wheel", "move_to", {}), CommandError);
}

TEST(SimBase, ReportsItsBumper) {
  Bench b;
  EXPECT_FALSE(b.robot.bumper_pressed());
  b.robot.base().set_bumper(true);
  ASSERT_TRUE(b.run_until("Base_BumperPressed", ms(20)));
  EXPECT_TRUE(b.robot.bumper_pressed());
  b.robot.base().set_bumper(false);
  ASSERT_TRUE(b.run_until("Base_BumperReleased", ms(20)));
  EXPECT_FALSE(b.robot.bumper_pressed());
}

// --- Arm

TEST(SimArm, MovesAtTheArmSpeed) {
  Bench b;
  std::uint64_t id = b.robot.send("arm", "move", {{"position", std::string("ptrt")}, {"rotation", std::string("rotrt")}});
  b.run_for(seconds(1));
  EXPECT_EQ(b.robot.world().arm_position, "");  // between poses
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  EXPECT_EQ(b.last().request_id, id);
  // |(0.20,0,0.40) - (0.25,0,0.50)| = 0.1118 m at 0.05 m/s.
  EXPECT_NEAR(to_seconds(b.last_at()), 0.01 + 0.111803 / 0.05, 0.011);
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(arm-pose ptrt rotrt)"));
}

TEST(SimArm, TakesAtLeastTheShortestMoveTime) {
  Bench b;
  b.robot.send("arm", "move", {{"position", std::string("ptr3")}, {"rotation", std::string("rotr3")}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  EXPECT_NEAR(to_seconds(b.last_at()), 1.01, 0.011);
}

TEST(SimArm, FailsForAnUnknownPose) {
  Bench b;
  b.robot.send("arm", "move", {{"position", std::string("ptr9")}, {"rotation", std::string("rotr3")}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFailed", ms(20)));
  EXPECT_NE(b.reason().find("unknown pose ptr9 rotr3"), std::string::npos) << b.reason();
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(arm-pose ptr3 rotr3)"));
}

TEST(SimArm, FacesASceneOnlyFromItsWaypoint) {
  Bench b;
  arm_to(b, b.world.scenes[0].approach, "Manus_ArmCommandFailed");
  EXPECT_NE(b.reason().find("the table is not in front of the robot"), std::string::npos) << b.reason();
  drive(b, "pt2");
  arm_to(b, b.world.scenes[0].approach);
}

TEST(SimArm, AnArmThatCannotMoveNeverArrives) {
  world::World w = testing::corridor();
  w.robot.arm_speed_m_s = 0;
  Bench b(w);
  b.robot.send("arm", "move", {{"position", std::string("ptrt")}, {"rotation", std::string("rotrt")}});
  b.run_for(seconds(60));
  EXPECT_TRUE(b.received.empty());
  EXPECT_TRUE(b.robot.arm().busy());  // the scenario's time-out ends the state
}

TEST(SimArm, OneCommandAtATime) {
  Bench b;
  std::uint64_t first = b.robot.send("arm", "move", {{"position", std::string("ptrt")}, {"rotation", std::string("rotrt")}});
  std::uint64_t second = b.robot.send("arm", "move", {{"position", std::string("ptrd")}, {"rotation", std::string("rotrd")}});
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFailed", ms(20)));
  EXPECT_EQ(b.last().request_id, second);
  ASSERT_TRUE(b.run_until("Manus_ArmCommandFulfilled"));
  EXPECT_EQ(b.last().request_id, first);
}

TEST(SimArm, StopLeavesTheArmBetweenPosesWithoutAnEvent) {
  Bench b;
  b.robot.send("arm", "move", {{"position", std::string("ptrt")}, {"rotation", std::string("rotrt")}});
  b.run_for(seconds(1));
  b.robot.send("arm", "stop");
  b.run_for(seconds(5));
  EXPECT_TRUE(b.received.empty());
  EXPECT_FALSE(b.robot.arm().busy());
  EXPECT_EQ(b.robot.world().arm_position, "");
  for (const std::string& f : midas::testing::sam_facts(b.robot.world())) EXPECT_EQ(f.find("(arm-pose"), std::string::npos) << f;
}

TEST(SimArm, TheBarrierIsCrossedWhenTheItemIsBetweenTheJaws) {
  Bench b;
  drive(b, "pt2");
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  arm_to(b, b.world.items[0].approach);
  Duration sent = b.now;
  expect_answer(b, {"arm", "move_until_barrier", {{"object", std::string("migralgine")}, {"max_distance_mm", std::int64_t{150}}}, 0},
                "Manus_OpticalBarrierCrossed");
  // 5 cm at 5 cm/s.
  EXPECT_NEAR(to_seconds(b.now - sent), 1.01, 0.011);
  EXPECT_EQ(b.robot.world().between_jaws, "migralgine");
}

TEST(SimArm, TheBarrierFailsAfterMaxDistanceWithTheGripperClosed) {
  Bench b;
  drive(b, "pt2");
  arm_to(b, b.world.items[0].approach);
  Duration sent = b.now;
  expect_answer(b, {"arm", "move_until_barrier", {{"object", std::string("migralgine")}, {"max_distance_mm", std::int64_t{150}}}, 0},
                "Manus_ArmCommandFailed");
  EXPECT_NEAR(to_seconds(b.now - sent), 3.01, 0.011);  // 15 cm at 5 cm/s
  EXPECT_NE(b.reason().find("the gripper is closed"), std::string::npos) << b.reason();
}

// --- Gripper

TEST(SimGripper, OpensAndClosesInTheGripperTime) {
  Bench b;
  Duration sent = b.now;
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  EXPECT_NEAR(to_seconds(b.now - sent), 1.01, 0.011);
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(clamp-open)"));
  gripper(b, "close", "SCLOSE_GRIPPER_FULL");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(not-clamp-open)"));
}

TEST(SimGripper, ClosingOnAnObjectFailsWhenNoneIsBetweenTheJaws) {
  Bench b;
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  gripper(b, "close", "SCLOSE_GRIPPER_ON_OBJECT", "Manus_ArmCommandFailed");
  EXPECT_NE(b.reason().find("nothing between the jaws"), std::string::npos);
  EXPECT_THROW(b.robot.send("gripper", "close", {{"action", std::string("SQUEEZE")}}), CommandError);
}

TEST(SimGripper, GraspsAndDropsAtTheWaypoint) {
  Bench b;
  grasp(b);
  EXPECT_EQ(b.robot.world().where("migralgine"), "in the gripper");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(clamp-holds migralgine)"));
  EXPECT_FALSE(midas::testing::holds(b.robot.world(), "(in-scene migralgine table)"));
  drive(b, "pt5");
  arm_to(b, *b.world.robot.arm.pose("drop"));
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(position migralgine pt5)"));
  EXPECT_EQ(b.robot.world().held, "");
}

TEST(SimGripper, HandsOverToThePersonAtTheirWaypoint) {
  Bench b;
  grasp(b);
  drive(b, "pt5");
  arm_to(b, *b.world.robot.arm.pose("hand_over"));
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(person-holds migralgine)"));
  bool taken = false;
  for (const auto& e : b.received) taken = taken || e.event.name == "User_ObjectTaken";
  EXPECT_TRUE(taken);
}

// An arm with other named poses than SAM's: "pour" and "wave", no hand-over; `person_takes`
// names the pose at which the person takes what the gripper lets go of (none: "").
world::World other_arm(const std::string& person_takes) {
  world::World w = testing::corridor();
  w.robot.arm.poses = {{"home", {"pth", "roth", {0.20, 0.0, 0.45}, {}}, {}},
                       {"pour", {"ptp", "rotp", {0.50, 0.0, 0.70}, {0, 0, 1.2}}, {}},
                       {"wave", {"ptw", "rotw", {0.30, 0.2, 0.90}, {}}, {}}};
  w.robot.arm.start = "home";
  w.robot.arm.person_takes = person_takes;
  return w;
}

TEST(SimArm, MovesToTheNamedPosesOfAnyArm) {
  Bench b(other_arm(""));
  EXPECT_EQ(b.robot.world().arm_position, "pth");  // its start role's pose
  EXPECT_DOUBLE_EQ(b.robot.world().arm_xyz.z, 0.45);
  arm_to(b, *b.world.robot.arm.pose("pour"));
  EXPECT_EQ(b.robot.world().arm_position, "ptp");
  EXPECT_EQ(b.robot.world().arm_rotation, "rotp");
  EXPECT_DOUBLE_EQ(b.robot.world().arm_xyz.z, 0.70);
  arm_to(b, *b.world.robot.arm.pose("wave"));
  EXPECT_EQ(b.robot.world().arm_position, "ptw");
  // SAM's transport pose is no pose of this arm.
  arm_to(b, {"ptrt", "rotrt", {}, {}}, "Manus_ArmCommandFailed");
  EXPECT_EQ(b.reason(), "unknown pose ptrt rotrt");
}

TEST(SimGripper, GivesToThePersonOnlyAtThePoseWhoseRoleSaysSo) {
  for (const std::string role : {"", "wave", "pour"}) {
    SCOPED_TRACE("person_takes: '" + role + "'");
    Bench b(other_arm(role));
    drive(b, "pt2");
    gripper(b, "open", "SOPEN_GRIPPER_FULL");
    arm_to(b, b.world.items[0].approach);
    expect_answer(b, {"arm", "move_until_barrier", {{"object", std::string("migralgine")}, {"max_distance_mm", std::int64_t{150}}}, 0},
                  "Manus_OpticalBarrierCrossed");
    gripper(b, "close", "SCLOSE_GRIPPER_ON_OBJECT");
    arm_to(b, *b.world.robot.arm.pose("wave"));
    drive(b, "pt5");
    gripper(b, "open", "SOPEN_GRIPPER_FULL");
    bool taken = false;
    for (const auto& e : b.received) taken = taken || e.event.name == "User_ObjectTaken";
    bool to_person = role == "wave";
    EXPECT_EQ(midas::testing::holds(b.robot.world(), "(person-holds migralgine)"), to_person);
    EXPECT_EQ(midas::testing::holds(b.robot.world(), "(position migralgine pt5)"), !to_person);
    EXPECT_EQ(taken, to_person);
  }
}

TEST(SimGripper, PutsAnItemInTheSceneItFaces) {
  Bench b;
  grasp(b);
  arm_to(b, b.world.scenes[0].approach);
  gripper(b, "open", "SOPEN_GRIPPER_FULL");
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(in-scene migralgine table)"));
  EXPECT_TRUE(midas::testing::holds(b.robot.world(), "(position migralgine pt2)"));
}

// --- Camera and display

TEST(SimCamera, RecognisesAnItemInTheSceneInView) {
  Bench b;
  Command look{"camera", "recognize", {{"scene", std::string("table")}, {"object", std::string("migralgine")}}, 0};
  expect_answer(b, look, "Camera_ObjectNotFound");
  EXPECT_NE(b.reason().find("not in view"), std::string::npos) << b.reason();
  drive(b, "pt2");
  Duration sent = b.now;
  expect_answer(b, look, "Camera_ObjectRecognized");
  EXPECT_NEAR(to_seconds(b.now - sent), 2.01, 0.011);
}

TEST(SimDisplay, KeepsTheLinesInOrder) {
  Bench b;
  b.robot.send("display", "show", {{"text", std::string("one")}, {"type", std::string("HIGH")}});
  b.tick();
  b.robot.send("display", "show", {{"text", std::string("two")}});
  ASSERT_EQ(b.robot.display().lines().size(), 2u);
  EXPECT_EQ(b.robot.display().lines()[0].text, "one");
  EXPECT_EQ(b.robot.display().lines()[0].type, "HIGH");
  EXPECT_EQ(b.robot.display().lines()[1].text, "two");
  EXPECT_GT(b.robot.display().lines()[1].at, b.robot.display().lines()[0].at);
}

}  // namespace
}  // namespace midas::robot
