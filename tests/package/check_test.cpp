// `check_robot_package`: SAM's package is sound; a copy broken in each of its files lists every
// problem at once, each at its file and line.
#include <gtest/gtest.h>

#include "../support/diagnostics_text.hpp"
#include "../support/sam_copy.hpp"
#include "package/robot_package.hpp"

namespace {

using namespace midas;

using midas::testing::text_of;

TEST(PackageCheck, SamsPackageIsSound) {
  package::RobotPackage p = package::load_robot_package(midas::testing::kSamDir);
  EXPECT_EQ(text_of(package::check_robot_package(p)), "");
  EXPECT_EQ(p.robot.name, "sam");
  ASSERT_EQ(p.requests.requests.size(), 4u);
  EXPECT_FALSE(p.requests.requests[0].urgent);
  EXPECT_TRUE(p.requests.requests[3].urgent) << "come: stop and come to me";
}

TEST(PackageCheck, EveryProblemOfEveryFileAtItsPlace) {
  midas::testing::SamCopy sam;
  sam.replace_in("handlers.yaml", "  open-clamp:\n", "  open-clamps:\n");
  sam.replace_in("handlers.yaml", "        - CommandArmStop()\n        - CommandBaseStop()\n        - DisplayMessage(Message=\"Emergency stop\"",
                 "        - CommandArmHalt()\n        - CommandBaseStop()\n        - DisplayMessage(Message=\"Emergency stop\"");
  sam.replace_in("handlers.yaml", "completion_event: Camera_ObjectRecognized", "completion_event: Camera_ObjectSeen");
  sam.replace_in("robot.yaml", "field: scene, type: scene}", "field: scene, type: furniture}");
  sam.replace_in("requests.yaml", "goal: (person-holds {item})", "goal: (person-has {item})");
  sam.replace_in("requests.yaml", "    book: [novel]", "    boook: [novel]");
  package::RobotPackage p = package::load_robot_package(sam.dir());
  std::string all = text_of(package::check_robot_package(p));
  const std::string d = sam.dir() + "/";
  EXPECT_NE(all.find(d + "domain.pddl:110:"), std::string::npos) << all;
  EXPECT_NE(all.find("error: operator 'open-clamp' of the domain has no handlers in " + d + "handlers.yaml"),
            std::string::npos) << all;
  EXPECT_NE(all.find("error: handlers for 'open-clamps', which is no operator of " + d + "domain.pddl"),
            std::string::npos) << all;
  EXPECT_NE(all.find("error: handler 'CommandArmHalt' is no command or latch of " + d + "robot.yaml"),
            std::string::npos) << all;
  EXPECT_NE(all.find("error: event 'Camera_ObjectSeen' is sent by no component of " + d + "robot.yaml"),
            std::string::npos) << all;
  EXPECT_NE(all.find(d + "robot.yaml:"), std::string::npos) << all;
  EXPECT_NE(all.find("error: argument Scene of camera.recognize has type 'furniture', which " + d +
                     "domain.pddl does not declare"),
            std::string::npos) << all;
  EXPECT_NE(all.find(d + "requests.yaml:"), std::string::npos) << all;
  EXPECT_NE(all.find("error: the goal of request 'hand' does not read: "), std::string::npos) << all;
  EXPECT_NE(all.find("error: names for 'boook', which is no object of the home"), std::string::npos) << all;
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 7) << all;
}

TEST(PackageCheck, APackageThatDoesNotReadListsEachFilesProblems) {
  midas::testing::SamCopy sam;
  sam.replace_in("robot.yaml", "name: sam", "name: [sam");
  sam.replace_in("requests.yaml", "slots:", "slots: {");
  try {
    package::load_robot_package(sam.dir());
    FAIL() << "loaded";
  } catch (const InputError& e) {
    std::string all = e.what();
    EXPECT_NE(all.find(sam.dir() + "/robot.yaml:"), std::string::npos) << all;
    EXPECT_NE(all.find(sam.dir() + "/requests.yaml:"), std::string::npos) << all;
  }
}

}  // namespace
