// The robot description (robot.yaml): SAM's as read, and a broken one's errors, every one at once.
#include <gtest/gtest.h>

#include "common/files.hpp"
#include "robot/description.hpp"

namespace {

using namespace midas;
using namespace midas::robot;

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/robot.yaml";

TEST(RobotDescription, SamsComponentsCommandsAndEvents) {
  RobotDescription d = read_robot_description(read_file(kSam), kSam);
  EXPECT_EQ(d.name, "sam");
  EXPECT_EQ(d.emergency_event, "User_EmergencyStop");
  ASSERT_NE(d.component("base"), nullptr);
  const CommandSpec* move = d.component("base")->command("move_to");
  ASSERT_NE(move, nullptr);
  EXPECT_EQ(move->handler, "CommandBaseMoveTo");
  ASSERT_EQ(move->args.size(), 2u);
  EXPECT_EQ(move->args[0].param, "Target");
  EXPECT_EQ(move->args[0].field, "target");
  EXPECT_EQ(move->args[0].type.kind, ArgType::Kind::Object);
  EXPECT_EQ(move->args[0].type.pddl_type, "point2d");  // PDDL names are case-insensitive
  EXPECT_EQ(move->drives_to, "target");
  EXPECT_EQ(move->answers, (std::vector<std::string>{"Base_MoveFulfilled", "Base_MoveFailed"}));
  const ComponentSpec* gripper = nullptr;
  const CommandSpec* close = d.command_of_handler("CommandGripperClose", &gripper);
  ASSERT_NE(close, nullptr);
  EXPECT_EQ(gripper->name, "gripper");
  EXPECT_EQ(close->args[0].type.one_of, (std::vector<std::string>{"SCLOSE_GRIPPER_FULL", "SCLOSE_GRIPPER_ON_OBJECT"}));
  EXPECT_TRUE(d.component("arm")->command("stop")->stop);
  ASSERT_NE(d.event("Base_MoveFailed"), nullptr);
  EXPECT_TRUE(d.event("Base_MoveFailed")->failure);
  EXPECT_EQ(d.event("Base_MoveFailed")->observes.kind, Observation::Kind::DoorClosed);
  EXPECT_EQ(d.event("Base_MoveFailed")->observes.field, "door");
  EXPECT_EQ(d.event("Camera_ObjectNotFound")->observes.kind, Observation::Kind::ItemNotFound);
  EXPECT_EQ(d.event("Manus_ArmCommandFailed")->observes.kind, Observation::Kind::Retry);
  EXPECT_FALSE(d.event("Home_DoorOpened")->failure);
  EXPECT_EQ(d.event("Home_DoorOpened")->observes.kind, Observation::Kind::DoorOpen);
  ASSERT_NE(d.latch("Base_IsBumperPressed"), nullptr);
  EXPECT_EQ(d.latch("Base_IsBumperPressed")->reset_by, "Base_BumperReleased");
  std::vector<std::string> handlers = d.handler_names();
  EXPECT_EQ(handlers.size(), 11u);  // ten commands and one latch; display.show is the run's own
  EXPECT_TRUE(std::is_sorted(handlers.begin(), handlers.end()));
}

TEST(RobotDescription, EveryProblemAtOnceWithItsPlace) {
  const std::string text = R"(name: tray
emergency_event: Stop_Pressed
display: screen
components:
  base:
    simulation: base
    commands:
      go:
        handler: Go
        args:
          - {param: To, field: to, type: place}
          - {param: To, field: again, type: place}
          - {field: speed}
        answers: [Arrived, Lost]
        drives_to: where
      halt: {handler: Go, stop: true, answers: [Arrived]}
    events:
      Arrived: {failure: maybe}
      Lost: {failure: true, observes: {door_gone: door}}
      Stuck: {observes: door_closed}
    wheels: 4
)";
  std::string e;
  try {
    read_robot_description(text, "robot.yaml");
  } catch (const InputError& err) {
    e = err.what();
  }
  EXPECT_NE(e.find("robot.yaml:2:18: error: the emergency event 'Stop_Pressed' is sent by no component"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.yaml:3:10: error: display names 'screen', which is no component"), std::string::npos) << e;
  EXPECT_NE(e.find("error: command base.go: parameter 'To' is given twice"), std::string::npos) << e;
  EXPECT_NE(e.find("error: command base.go: an argument without 'param'"), std::string::npos) << e;
  EXPECT_NE(e.find("error: command base.go: drives_to names 'where', which is none of its fields"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.yaml:16:7: error: handler 'Go' is sent by two commands (the first at line 8)"), std::string::npos) << e;
  EXPECT_NE(e.find("error: command base.halt stops at once: it has no answers"), std::string::npos) << e;
  EXPECT_NE(e.find("error: failure is 'maybe': expected true or false"), std::string::npos) << e;
  EXPECT_NE(e.find("error: event 'Lost': observes 'door_gone' is none of"), std::string::npos) << e;
  EXPECT_NE(e.find("error: event 'Stuck': observes door_closed needs the field"), std::string::npos) << e;
  EXPECT_NE(e.find("error: unknown key 'wheels' in component 'base'"), std::string::npos) << e;
}

}  // namespace
