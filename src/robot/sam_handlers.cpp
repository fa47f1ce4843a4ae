#include "robot/sam_handlers.hpp"

#include <algorithm>
#include <set>

namespace midas::robot {
namespace {

template <class F>
void sending(F&& send) {
  try {
    send();
  } catch (const CommandError& e) {
    throw exec::HandlerError(e.what());
  }
}

std::vector<std::string> sorted(std::set<std::string> s) { return {s.begin(), s.end()}; }

}  // namespace

void register_sam_handlers(exec::HandlerRegistry& r, CommandPort& robot) {
  const world::World& w = robot.world().world();
  std::set<std::string> waypoints, items, scenes, positions, rotations, doors;
  for (const auto& p : w.waypoints) waypoints.insert(p.name);
  for (const auto& d : w.doors) doors.insert(d.name);
  for (const auto& i : w.items) items.insert(i.name);
  for (const auto& s : w.scenes) scenes.insert(s.name);
  for (const KnownArmPose& p : robot.world().arm_poses()) {
    if (!p.pose.position.empty()) positions.insert(p.pose.position);
    if (!p.pose.rotation.empty()) rotations.insert(p.pose.rotation);
  }
  using exec::ParamName;

  // Mobile base.
  r.add("CommandBaseMoveTo",
        {ParamName("Target").one_of(sorted(waypoints)), ParamName("Heading").one_of({w.robot.heading})},
        [&robot](const std::string& target, const std::string& heading) {
          sending([&] { robot.send("base", "move_to", {{"target", target}, {"heading", heading}}); });
        },
        "drives the base to a waypoint -> Base_MoveFulfilled | Base_MoveFailed");
  r.add("CommandBaseApproach", {ParamName("Object").one_of(sorted(items))},
        [&robot](const std::string& object) {
          sending([&] { robot.send("base", "approach", {{"object", object}}); });
        },
        "drives the base closer until the object lies within the arm's reach (0 m if it does) -> "
        "Base_ApproachFulfilled | Base_ApproachFailed");
  r.add("CommandBaseStop", {}, [&robot] { sending([&] { robot.send("base", "stop"); }); },
        "stops the base at once (no event)");
  r.add("Base_IsBumperPressed", {}, [&robot] { return robot.bumper_pressed(); },
        "condition: the base's bumper touches something");

  // MANUS arm and gripper.
  r.add("CommandArmMoveCartesian",
        {ParamName("Position").one_of(sorted(positions)), ParamName("Rotation").one_of(sorted(rotations))},
        [&robot](const std::string& position, const std::string& rotation) {
          sending([&] { robot.send("arm", "move", {{"position", position}, {"rotation", rotation}}); });
        },
        "moves the gripper to a named pose -> Manus_ArmCommandFulfilled | Manus_ArmCommandFailed");
  r.add("CommandArmMoveUntilBarrier", {ParamName("Object").one_of(sorted(items)), "MaxDistance"},
        [&robot](const std::string& object, std::int64_t max_mm) {
          sending([&] {
            robot.send("arm", "move_until_barrier", {{"object", object}, {"max_distance_mm", max_mm}});
          });
        },
        "moves the gripper forward until the object crosses the optical barrier (MaxDistance mm at most) "
        "-> Manus_OpticalBarrierCrossed | Manus_ArmCommandFailed");
  ParamName door_param("Door");
  if (!doors.empty()) door_param.one_of(sorted(doors));
  r.add("CommandArmOpenDoor", {door_param},
        [&robot](const std::string& door) { sending([&] { robot.send("arm", "open_door", {{"door", door}}); }); },
          "pushes the door's handle open (the base within reach of it) -> Manus_ArmCommandFulfilled | "
          "Manus_ArmCommandFailed");
  r.add("CommandArmStop", {}, [&robot] { sending([&] { robot.send("arm", "stop"); }); },
        "stops the arm at once (no event)");
  r.add("CommandGripperOpen", {ParamName("GripperAction").one_of({"SOPEN_GRIPPER_FULL"})},
        [&robot](const std::string& action) { sending([&] { robot.send("gripper", "open", {{"action", action}}); }); },
        "opens the gripper -> Manus_ArmCommandFulfilled | Manus_ArmCommandFailed");
  r.add("CommandGripperClose",
        {ParamName("GripperAction").one_of({"SCLOSE_GRIPPER_FULL", "SCLOSE_GRIPPER_ON_OBJECT"})},
        [&robot](const std::string& action) {
          sending([&] { robot.send("gripper", "close", {{"action", action}}); });
        },
        "closes the gripper (ON_OBJECT: on the item between the jaws) -> Manus_ArmCommandFulfilled | "
        "Manus_ArmCommandFailed");

  // Cameras.
  r.add("CommandCameraRecognize",
        {ParamName("Scene").one_of(sorted(scenes)), ParamName("Object").one_of(sorted(items))},
        [&robot](const std::string& scene, const std::string& object) {
          sending([&] { robot.send("camera", "recognize", {{"scene", scene}, {"object", object}}); });
        },
        "looks for the object in the scene -> Camera_ObjectRecognized | Camera_ObjectNotFound");
}

std::vector<std::string> sam_handler_names() {
  return {"Base_IsBumperPressed", "CommandArmMoveCartesian", "CommandArmMoveUntilBarrier", "CommandArmOpenDoor",
          "CommandArmStop",      "CommandBaseApproach",     "CommandBaseMoveTo",          "CommandBaseStop",
          "CommandCameraRecognize", "CommandGripperClose",  "CommandGripperOpen"};
}

}  // namespace midas::robot
