#pragma once
// The home graph's vocabulary (namespace urn:midas:home#, docs/home-graph.md): its classes, its
// properties with the kinds of things they join, and the IRIs of the robot, the person and the
// routes. The graph builder, the Turtle checker and the updates use these names; a binding's
// SPARQL uses the same words.
#include <array>
#include <string>
#include <string_view>

namespace midas::world::vocabulary {

// Classes.
inline constexpr const char* kRoom = "Room";
inline constexpr const char* kDoor = "Door";
inline constexpr const char* kWaypoint = "Waypoint";
inline constexpr const char* kScene = "Scene";
inline constexpr const char* kItem = "Item";
inline constexpr const char* kPersonClass = "Person";
inline constexpr const char* kRobotClass = "Robot";
inline constexpr const char* kHeading = "Heading";
inline constexpr const char* kArmPosition = "ArmPosition";
inline constexpr const char* kArmRotation = "ArmRotation";
inline constexpr const char* kArmPose = "ArmPose";
inline constexpr const char* kRoute = "Route";

// The robot and the person (one of each).
inline constexpr const char* kRobot = "robot";
inline constexpr const char* kPerson = "person";

// Properties.
inline constexpr const char* kLabel = "label";
inline constexpr const char* kIcon = "icon";
inline constexpr const char* kX = "x";
inline constexpr const char* kY = "y";
inline constexpr const char* kZ = "z";
inline constexpr const char* kTheta = "theta";
inline constexpr const char* kRoll = "roll";
inline constexpr const char* kPitch = "pitch";
inline constexpr const char* kYaw = "yaw";
inline constexpr const char* kInRoom = "inRoom";
inline constexpr const char* kIsVirtual = "isVirtual";
inline constexpr const char* kJoins = "joins";
inline constexpr const char* kIsOpen = "isOpen";
inline constexpr const char* kHasSensor = "hasSensor";
inline constexpr const char* kOpenable = "openable";
inline constexpr const char* kHandleReach = "handleReach";
inline constexpr const char* kOpeningTime = "openingTime";
inline constexpr const char* kHandleReachableFrom = "handleReachableFrom";
inline constexpr const char* kAtWaypoint = "atWaypoint";
inline constexpr const char* kApproachPosition = "approachPosition";
inline constexpr const char* kApproachRotation = "approachRotation";
inline constexpr const char* kInScene = "inScene";
inline constexpr const char* kServedAt = "servedAt";
inline constexpr const char* kHolds = "holds";
inline constexpr const char* kStartsAt = "startsAt";
inline constexpr const char* kHeadingOf = "heading";
inline constexpr const char* kSpeed = "speed";
inline constexpr const char* kReach = "reach";
inline constexpr const char* kCurrentArmPosition = "armPosition";
inline constexpr const char* kCurrentArmRotation = "armRotation";
inline constexpr const char* kHasPose = "hasPose";
inline constexpr const char* kPosePosition = "posePosition";
inline constexpr const char* kPoseRotation = "poseRotation";
inline constexpr const char* kRole = "role";
inline constexpr const char* kGripperOpen = "gripperOpen";
inline constexpr const char* kFrom = "from";
inline constexpr const char* kTo = "to";
inline constexpr const char* kLength = "length";
inline constexpr const char* kDriveTime = "driveTime";
inline constexpr const char* kThroughDoor = "throughDoor";

// What a property joins: its subjects' classes (any of, '|'-separated) and its value: a class of
// the vocabulary, or an XSD datatype (lowercase first letter). `single`: at most one value per
// subject.
struct PropertySpec {
  const char* name;
  const char* subjects;
  const char* value;
  bool single;
};

inline constexpr std::array<const char*, 12> kClasses = {kRoom,        kDoor,        kWaypoint,    kScene,
                                                         kItem,        kPersonClass, kRobotClass,  kHeading,
                                                         kArmPosition, kArmRotation, kArmPose,     kRoute};

inline constexpr std::array<PropertySpec, 41> kProperties = {{
    {kLabel, "Room|Door|Waypoint|Scene|Item|Person|Robot|ArmPose", "string", true},
    {kIcon, "Item", "string", true},
    {kX, "Waypoint|ArmPosition", "double", true},
    {kY, "Waypoint|ArmPosition", "double", true},
    {kZ, "ArmPosition", "double", true},
    {kTheta, "Waypoint", "double", true},
    {kRoll, "ArmRotation", "double", true},
    {kPitch, "ArmRotation", "double", true},
    {kYaw, "ArmRotation", "double", true},
    {kInRoom, "Waypoint|Scene", kRoom, true},
    {kIsVirtual, "Waypoint", "boolean", true},
    {kJoins, "Door", kRoom, false},
    {kIsOpen, "Door", "boolean", true},
    {kHasSensor, "Door", "boolean", true},
    {kOpenable, "Door", "boolean", true},
    {kHandleReach, "Door", "double", true},
    {kOpeningTime, "Door", "integer", true},
    {kHandleReachableFrom, "Door", kWaypoint, false},
    {kAtWaypoint, "Robot|Scene|Item", kWaypoint, true},
    {kApproachPosition, "Scene|Item", kArmPosition, true},
    {kApproachRotation, "Scene|Item", kArmRotation, true},
    {kInScene, "Item", kScene, true},
    {kServedAt, "Person", kWaypoint, true},
    {kHolds, "Robot|Person", kItem, false},
    {kStartsAt, "Robot", kWaypoint, true},
    {kHeadingOf, "Robot", kHeading, true},
    {kSpeed, "Robot", "double", true},
    {kReach, "Robot", "double", true},
    {kCurrentArmPosition, "Robot", kArmPosition, true},
    {kCurrentArmRotation, "Robot", kArmRotation, true},
    {kHasPose, "Robot", kArmPose, false},
    {kPosePosition, "ArmPose", kArmPosition, true},
    {kPoseRotation, "ArmPose", kArmRotation, true},
    {kRole, "ArmPose", "string", false},
    {kGripperOpen, "Robot", "boolean", true},
    {kFrom, "Route", kWaypoint, true},
    {kTo, "Route", kWaypoint, true},
    {kLength, "Route", "double", true},
    {kDriveTime, "Route", "integer", true},
    {kThroughDoor, "Route", kDoor, true},
    {"comment", "Room|Door|Waypoint|Scene|Item|Person|Robot|Heading|ArmPosition|ArmRotation|ArmPose|Route", "string", false},
}};

// A route's IRI local name: names of things hold no '.', so "route.w1.w2" names one pair.
inline std::string route_name(std::string_view from, std::string_view to) {
  return "route." + std::string(from) + "." + std::string(to);
}

// A named arm pose's IRI local name ("pose.rest"): apart from the other things' names, which hold no '.'.
inline std::string pose_name(std::string_view pose) { return "pose." + std::string(pose); }

}  // namespace midas::world::vocabulary
