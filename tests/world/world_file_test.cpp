// The world file: the example loads whole; each kind of mistake is refused with file:line:col
// and the field it concerns, several at once.
#include <gtest/gtest.h>

#include "grids.hpp"
#include "world/world_file.hpp"

namespace midas::world {
namespace {

// A 2 m x 1 m room at 0.1 m per cell with one occupied cell at (1.05, 0.55).
OccupancyGrid room_map(const std::string&) {
  World w = testing::world_from_art({
      "....................",
      "....................",
      "....................",
      "....................",
      "..........#.........",
      "....................",
      "....................",
      "....................",
      "....................",
      "....................",
  });
  return w.map;
}

const std::string kValid = R"(map: room.yaml
robot:
  start: p1
  radius: 0.1
  arm:
    poses: [{name: rest, position: pr, rotation: rr},
            {name: transport, position: pt, rotation: rt}, {name: drop, position: pd, rotation: rd},
            {name: hand_over, position: ph, rotation: rh}]
    roles: {start: rest, person_takes: hand_over}
person: {waypoint: p2}
rooms:
  - {name: den, area: [[0, 0], [2, 0], [2, 1], [0, 1]]}
waypoints:
  - {name: p1, pose: [0.3, 0.5, 0]}
  - {name: p2, pose: [1.7, 0.5, 3.14]}
scenes:
  - {name: desk, waypoint: p2, approach: {position: pa, rotation: ra, xyz: [0.4, 0, 0.7], rpy: [0, 1.2, 0]}}
items:
  - {name: pen, label: blue pen, icon: "P", scene: desk, approach: {position: pb, rotation: rb}}
)";

World read(const std::string& text) { return read_world(text, "w.yaml", room_map); }

std::string errors(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(WorldFile, ReadsEverySection) {
  World w = read(kValid);
  EXPECT_EQ(w.map_file, "room.yaml");
  EXPECT_EQ(w.robot.start, "p1");
  EXPECT_EQ(w.robot.heading, "");  // none given: a domain without angles
  EXPECT_DOUBLE_EQ(w.robot.radius_m, 0.1);
  EXPECT_DOUBLE_EQ(w.robot.speed_m_s, 0.2);
  EXPECT_EQ(w.robot.arm.pose("hand_over")->position, "ph");
  EXPECT_EQ(w.person.name, "the person");
  ASSERT_EQ(w.waypoints.size(), 2u);
  EXPECT_EQ(w.waypoints[1].room, "den");  // found from the room's area
  EXPECT_EQ(w.waypoints[1].where.line, 15);
  ASSERT_NE(w.scene("desk"), nullptr);
  EXPECT_DOUBLE_EQ(w.scene("desk")->approach.xyz.z, 0.7);
  EXPECT_EQ(w.scene("desk")->room, "den");
  ASSERT_NE(w.item("pen"), nullptr);
  EXPECT_EQ(w.item("pen")->waypoint, "p2");  // from its scene
  EXPECT_EQ(w.item("pen")->label, "blue pen");
  EXPECT_EQ(w.item("pen")->where.line, 19);
  EXPECT_EQ(w.map.width, 20);
  EXPECT_DOUBLE_EQ(w.via_radius_m, 0.4);
}

TEST(WorldFile, LoadsTheExampleApartment) {
  World w = load_world(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/world.yaml");
  EXPECT_EQ(w.waypoints.size(), 9u);
  EXPECT_EQ(w.doors.size(), 6u);
  EXPECT_EQ(w.person.waypoint, "pt5");
  EXPECT_EQ(w.item("migralgine")->waypoint, "pt2");
  EXPECT_EQ(w.waypoint("pt5")->room, "living-room");
  EXPECT_EQ(w.map.width, 260);
}

TEST(WorldFile, RefusesUnknownKeys) {
  EXPECT_EQ(errors(replaced(kValid, "  radius: 0.1", "  raduis: 0.1")),
            "w.yaml:4:3: error: unknown key 'raduis' in 'robot' (expected start, heading, radius, speed, arm_speed, arm, holds)");
  EXPECT_EQ(errors(replaced(kValid, "{name: p1, pose", "{name: p1, room: den, pos")),
            "w.yaml:14:5: error: a waypoint has no 'pose'\n"
            "w.yaml:14:27: error: unknown key 'pos' in a waypoint (expected name, pose, room)");
}

TEST(WorldFile, RefusesMissingFields) {
  EXPECT_EQ(errors(replaced(kValid, "  start: p1\n", "")), "w.yaml:3:3: error: 'robot' has no 'start'");
  EXPECT_EQ(errors(replaced(kValid, ", approach: {position: pb, rotation: rb}", "")),
            "w.yaml:19:5: error: an item has no 'approach'");
}

TEST(WorldFile, ReadsTheArmsNamedPosesAndRoles) {
  // Another arm than SAM's: a pour and a wave pose, no hand-over, the person takes at "wave".
  std::string other = replaced(replaced(kValid, R"(    poses: [{name: rest, position: pr, rotation: rr},
            {name: transport, position: pt, rotation: rt}, {name: drop, position: pd, rotation: rd},
            {name: hand_over, position: ph, rotation: rh}]
    roles: {start: rest, person_takes: hand_over}
)", R"(    poses:
      - {name: folded, position: pf, rotation: rf, xyz: [0.1, 0, 0.3], rpy: [0, 1.5, 0]}
      - {name: pour, position: pp, rotation: rp, xyz: [0.4, 0, 0.6]}
      - {name: wave, position: pw, rotation: rw}
    roles: {start: folded, person_takes: wave}
)"), "", "");
  World w = read(other);
  ASSERT_EQ(w.robot.arm.poses.size(), 3u);
  EXPECT_EQ(w.robot.arm.poses[1].name, "pour");
  EXPECT_EQ(w.robot.arm.poses[1].pose.position, "pp");
  EXPECT_EQ(w.robot.arm.poses[1].pose.rotation, "rp");
  EXPECT_DOUBLE_EQ(w.robot.arm.poses[1].pose.xyz.z, 0.6);
  EXPECT_EQ(w.robot.arm.poses[1].where.line, 8);
  EXPECT_EQ(w.robot.arm.start, "folded");
  EXPECT_DOUBLE_EQ(w.robot.arm.start_pose()->rpy.y, 1.5);
  EXPECT_EQ(w.robot.arm.person_takes, "wave");
  EXPECT_EQ(w.robot.arm.pose("hand_over"), nullptr);
  // No poses: an armless robot's arm gives only its reach.
  World armless = read(replaced(other, R"(    poses:
      - {name: folded, position: pf, rotation: rf, xyz: [0.1, 0, 0.3], rpy: [0, 1.5, 0]}
      - {name: pour, position: pp, rotation: rp, xyz: [0.4, 0, 0.6]}
      - {name: wave, position: pw, rotation: rw}
    roles: {start: folded, person_takes: wave}
)", "    reach: 0.5\n"));
  EXPECT_TRUE(armless.robot.arm.poses.empty());
  EXPECT_EQ(armless.robot.arm.start_pose(), nullptr);
}

TEST(WorldFile, RefusesABadArmPose) {
  // A name given twice.
  EXPECT_EQ(errors(replaced(kValid, "{name: drop,", "{name: rest,")),
            "w.yaml:7:60: error: arm pose 'rest' is defined twice (first at line 6)");
  // A field missing: the name, the position, the rotation.
  EXPECT_EQ(errors(replaced(kValid, "{name: drop, ", "{")), "w.yaml:7:60: error: an arm pose has no 'name'");
  EXPECT_EQ(errors(replaced(kValid, "{name: drop, position: pd, ", "{name: drop, ")),
            "w.yaml:7:60: error: 'drop' has no 'position'");
  EXPECT_EQ(errors(replaced(kValid, "position: pd, rotation: rd}", "position: pd}")),
            "w.yaml:7:60: error: 'drop' has no 'rotation'");
  EXPECT_EQ(errors(replaced(kValid, "rotation: rd}", "rotation: rd, speed: 2}")),
            "w.yaml:7:101: error: unknown key 'speed' in an arm pose (expected name, position, rotation, xyz, rpy)");
  std::string not_a_list = replaced(kValid, R"(    poses: [{name: rest, position: pr, rotation: rr},
            {name: transport, position: pt, rotation: rt}, {name: drop, position: pd, rotation: rd},
            {name: hand_over, position: ph, rotation: rh}]
)", "    poses: {name: rest, position: pr, rotation: rr}\n");
  EXPECT_EQ(errors(not_a_list), "w.yaml:6:12: error: 'poses' should be a list");  // and no role is checked
}

TEST(WorldFile, RefusesABadArmRole) {
  EXPECT_EQ(errors(replaced(kValid, "person_takes: hand_over", "person_takes: give")),
            "w.yaml:9:40: error: role 'person_takes' names an unknown pose 'give' (known: rest, transport, drop, hand_over)");
  EXPECT_EQ(errors(replaced(kValid, "start: rest", "start: home")),
            "w.yaml:9:20: error: role 'start' names an unknown pose 'home' (known: rest, transport, drop, hand_over)");
  EXPECT_EQ(errors(replaced(kValid, "{start: rest, ", "{")),
            "w.yaml:9:12: error: the arm has poses but no role 'start' (roles: {start: POSE}, where the arm starts)");
  EXPECT_EQ(errors(replaced(kValid, "    roles: {start: rest, person_takes: hand_over}\n", "")),
            "w.yaml:6:5: error: the arm has poses but no role 'start' (roles: {start: POSE}, where the arm starts)");
  EXPECT_EQ(errors(replaced(kValid, "start: rest", "begin: rest")),
            "w.yaml:9:12: error: the arm has poses but no role 'start' (roles: {start: POSE}, where the arm starts)\n"
            "w.yaml:9:13: error: unknown key 'begin' in 'roles' (expected start, person_takes)");
  // The old form, one key per pose, says what the arm takes now.
  EXPECT_EQ(errors(replaced(kValid, "    roles:", "    rest: {position: pr, rotation: rr}\n    roles:")),
            "w.yaml:9:5: error: unknown key 'rest' in 'arm' (expected reach, poses, roles)");
}

TEST(WorldFile, RefusesDuplicateNames) {
  EXPECT_EQ(errors(replaced(kValid, "{name: p2, pose", "{name: p1, pose")),
            "w.yaml:10:20: error: unknown waypoint 'p2' (known: p1)\n"
            "w.yaml:15:5: error: waypoint 'p1' is defined twice (first at line 14)\n"
            "w.yaml:17:28: error: unknown waypoint 'p2' (known: p1)");
  // Waypoints, scenes, items and arm poses are all PDDL objects of one problem.
  EXPECT_EQ(errors(replaced(kValid, "{name: pen,", "{name: p2,")),
            "w.yaml:19:5: error: item 'p2' has the name of the waypoint at line 15");
  EXPECT_EQ(errors(replaced(kValid, "{position: pb, rotation: rb}", "{position: pa, rotation: rb, xyz: [0.1, 0.2, 0.3]}")),
            "w.yaml:19:68: error: arm position 'pa' is given two different values");
}

TEST(WorldFile, RefusesUnknownReferences) {
  EXPECT_EQ(errors(replaced(kValid, "person: {waypoint: p2}", "person: {waypoint: p9}")),
            "w.yaml:10:20: error: unknown waypoint 'p9' (known: p1, p2)");
  EXPECT_EQ(errors(replaced(kValid, "scene: desk", "scene: shelf")),
            "w.yaml:19:52: error: unknown scene 'shelf' (known: desk)");
  EXPECT_EQ(errors(replaced(kValid, "{name: p1, pose: [0.3, 0.5, 0]}", "{name: p1, room: attic, pose: [0.3, 0.5, 0]}")),
            "w.yaml:14:22: error: unknown room 'attic' (known: den)");
}

TEST(WorldFile, RefusesBadPolygonsAndNumbers) {
  EXPECT_EQ(errors(replaced(kValid, "area: [[0, 0], [2, 0], [2, 1], [0, 1]]", "area: [[0, 0], [2, 0]]")),
            "w.yaml:12:23: error: 'area' has 2 vertices; a polygon needs at least 3");
  EXPECT_EQ(errors(replaced(kValid, "pose: [0.3, 0.5, 0]", "pose: [0.3, half, 0]")),
            "w.yaml:14:28: error: 'pose' should be a number, not 'half'");
  EXPECT_EQ(errors(replaced(kValid, "pose: [0.3, 0.5, 0]", "pose: [0.3, 0.5]")),
            "w.yaml:14:22: error: 'pose' should be [x, y, theta]");
  EXPECT_EQ(errors(replaced(kValid, "radius: 0.1", "radius: .nan")),
            "w.yaml:4:11: error: 'radius' should be a finite number, not '.nan'");
}

TEST(WorldFile, RefusesWaypointsTheBaseCannotStandOn) {
  // (1.05, 0.55) is the occupied cell; with the 0.1 m radius its neighbours are blocked too.
  EXPECT_EQ(errors(replaced(kValid, "pose: [0.3, 0.5, 0]", "pose: [1.15, 0.55, 0]")),
            "w.yaml:14:22: error: waypoint 'p1' is in an obstacle (inflated by the robot's radius)");
  std::string zoned = replaced(kValid, "waypoints:", "forbidden:\n  - {name: rug, area: [[0, 0], [0.6, 0], [0.6, 1], [0, 1]]}\nwaypoints:");
  EXPECT_EQ(errors(zoned), "w.yaml:16:22: error: waypoint 'p1' is in forbidden zone 'rug'");
  EXPECT_EQ(errors(replaced(kValid, "pose: [0.3, 0.5, 0]", "pose: [-3, 0.5, 0]")),
            "w.yaml:14:22: error: waypoint 'p1' is outside the map");
}

TEST(WorldFile, ReportsSeveralProblemsAtOnce) {
  std::string bad = replaced(replaced(replaced(kValid, "  radius: 0.1", "  radius: wide"), "scene: desk", "scene: bench"),
                             "{name: den,", "{name: Den,");
  std::string e = errors(bad);
  EXPECT_NE(e.find("w.yaml:4:11: error: 'radius' should be a number, not 'wide'"), std::string::npos) << e;
  EXPECT_NE(e.find("w.yaml:12:12: error: 'name' 'Den' is not a name"), std::string::npos) << e;
  EXPECT_NE(e.find("w.yaml:19:52: error: unknown scene 'bench' (known: desk)"), std::string::npos) << e;
}

TEST(WorldFile, TheRobotMayStartHoldingAnItem) {
  std::string held = replaced(replaced(kValid, "  radius: 0.1\n", "  radius: 0.1\n  holds: pen\n"), " scene: desk,", "");
  World w = read(held);
  EXPECT_EQ(w.robot.holding, "pen");
  EXPECT_EQ(w.item("pen")->waypoint, "");
  EXPECT_EQ(errors(replaced(kValid, "  radius: 0.1\n", "  radius: 0.1\n  holds: pen\n")),
            "w.yaml:20:5: error: item 'pen' is in the robot's clamp ('holds' of 'robot'): give it no 'scene' or 'waypoint'");
  EXPECT_EQ(errors(replaced(held, "holds: pen", "holds: ink")),
            "w.yaml:5:10: error: unknown item 'ink' (known: pen)\n"
            "w.yaml:20:5: error: an item needs a 'scene' (where it lies) or a 'waypoint', unless the robot 'holds' it");
}

// The arm's reach, and where an item really lies (robot frame at its waypoint).
TEST(WorldFile, ReadsTheArmsReachAndWhereAnItemLies) {
  World plain = read(kValid);
  EXPECT_DOUBLE_EQ(plain.robot.arm.reach_m, 0.8);  // the MANUS's, by default
  EXPECT_FALSE(plain.item("pen")->at.has_value());
  // Without `at`, where its approach pose says: at its waypoint (no xyz given: the base's centre).
  ASSERT_TRUE(item_point(plain, *plain.item("pen")).has_value());
  EXPECT_NEAR(item_point(plain, *plain.item("pen"))->x, 1.7, 1e-9);
  std::string far = replaced(replaced(kValid, "  arm:\n", "  arm:\n    reach: 0.9\n"), "scene: desk,",
                             "scene: desk, at: [0.5, 0.1, 0.7],");
  World w = read(far);
  EXPECT_DOUBLE_EQ(w.robot.arm.reach_m, 0.9);
  ASSERT_TRUE(w.item("pen")->at.has_value());
  EXPECT_DOUBLE_EQ(w.item("pen")->at->y, 0.1);
  // p2 stands at (1.7, 0.5) facing -x (3.14): 0.5 m ahead and 0.1 m to its left is (1.2, 0.4).
  auto p = item_point(w, *w.item("pen"));
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 1.2, 1e-2);
  EXPECT_NEAR(p->y, 0.4, 1e-2);
}

TEST(WorldFile, RefusesABadReachOrPlace) {
  std::string reach = replaced(kValid, "  arm:\n", "  arm:\n    reach: -1\n");
  EXPECT_EQ(errors(reach), "w.yaml:6:12: error: 'reach' should be positive (metres)");
  EXPECT_EQ(errors(replaced(reach, "reach: -1", "reach: far")), "w.yaml:6:12: error: 'reach' should be a number, not 'far'");
  // The desk's approach pose lies 0.4 m ahead: beyond a reach of 0.3 m.
  EXPECT_EQ(errors(replaced(reach, "reach: -1", "reach: 0.3")),
            "w.yaml:18:76: error: the pose lies 0.40 m from the base's centre, beyond the arm's reach of 0.30 m");
  EXPECT_EQ(errors(replaced(kValid, "xyz: [0.4, 0, 0.7]", "xyz: [0.9, 0, 0.7]")),
            "w.yaml:17:76: error: the pose lies 0.90 m from the base's centre, beyond the arm's reach of 0.80 m "
            "(the default; set robot.arm.reach)");
  EXPECT_EQ(errors(replaced(kValid, "scene: desk,", "scene: desk, at: [0.5, 0.1],")),
            "w.yaml:19:62: error: 'at' should be [x, y, z] in metres, ahead, left and up of the base at the item's waypoint");
  EXPECT_EQ(errors(replaced(kValid, "scene: desk,", "scene: desk, at: [0.5, .inf, 0],")),
            "w.yaml:19:68: error: 'at' should be a finite number, not '.inf'");
  // p2 at x = 1.7 facing -x: 5 m ahead is outside the 2 m x 1 m map.
  EXPECT_EQ(errors(replaced(kValid, "scene: desk,", "scene: desk, at: [5, 0, 0],")),
            "w.yaml:19:62: error: item 'pen' lies at (-3.30, 0.51) of the map frame, outside the map");
  std::string held = replaced(replaced(kValid, "  radius: 0.1\n", "  radius: 0.1\n  holds: pen\n"), " scene: desk,", " at: [0.5, 0, 0],");
  EXPECT_EQ(errors(held), "w.yaml:20:49: error: item 'pen' is in the robot's clamp: it lies nowhere, give it no 'at'");
}

TEST(WorldFile, KeepsItsFaultsWithTheirPlace) {
  World w = read(kValid + "faults:\n  - door-closed=front@12\n  - arm-fails\n");
  ASSERT_EQ(w.faults.size(), 2u);
  EXPECT_EQ(w.faults[0].text, "door-closed=front@12");  // checked by robot::parse_faults, not here
  EXPECT_EQ(w.faults[0].where.file, "w.yaml");
  EXPECT_EQ(w.faults[0].where.line, 21);
  EXPECT_EQ(w.faults[0].where.column, 5);
  EXPECT_EQ(w.faults[1].where.line, 22);
  EXPECT_TRUE(read(kValid + "faults: []\n").faults.empty());
  EXPECT_EQ(errors(kValid + "faults:\n  - {door-closed: front}\n"),
            "w.yaml:21:5: error: each entry of 'faults' is one fault, NAME[=ARG][@SECONDS] as --fault takes it");
  EXPECT_EQ(errors(kValid + "faults: arm-fails\n"), "w.yaml:20:9: error: 'faults' should be a list");
}

TEST(WorldFile, RefusesMalformedYaml) {
  EXPECT_EQ(errors("map: [x\n"), "w.yaml:2:1: error: YAML: did not find expected ',' or ']' while parsing a flow sequence begun at line 1, column 6");
  EXPECT_EQ(errors("- just\n- a list\n"),
            "w.yaml:1:1: error: a world file is a YAML mapping with 'map', 'robot', 'person' and 'waypoints'");
  EXPECT_EQ(errors(""), "w.yaml:1:1: error: a world file is a YAML mapping with 'map', 'robot', 'person' and 'waypoints'");
  EXPECT_EQ(errors(std::string(40, '[')), "w.yaml:1:33: error: brackets nested more than 32 deep");
}

TEST(WorldFile, MapErrorsComeThrough) {
  try {
    load_world(std::string(MIDAS_SOURCE_DIR) + "/tests/data/world/bad-map/world.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("map.pgm: error: PGM: truncated data"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace midas::world
