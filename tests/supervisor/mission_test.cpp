// The whole job on the SAM apartment (examples/sam): each of the example's scenarios reaches its
// goal in the simulated world, and each fault ends in a failure report that names the state and
// the cause, with the robot stopped. Every check reads the final world, not only the outcome.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/files.hpp"
#include "robot/sim_world.hpp"
#include "supervisor/mission.hpp"
#include "../support/sam_copy.hpp"
#include "../support/simulated_mission.hpp"

namespace {

using namespace midas;
using supervisor::Mission;
using supervisor::MissionOptions;
using supervisor::MissionOutcome;
using supervisor::MissionReport;
using midas::testing::simulated;

// A robot that takes no injected faults (as one behind a broker): the mission refuses them.
struct RobotWithoutFaults : robot::RobotProvider {
  std::unique_ptr<robot::RobotLink> open(const robot::RobotSetup&) override { throw std::runtime_error("not opened"); }
  std::string why_no_faults() const override { return "this test's robot takes no faults"; }
};

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";

// Records what the mission tells its observer.
struct Recorder : supervisor::MissionObserver {
  std::vector<std::string> states;
  std::string plan_goal;
  std::size_t plan_steps = 0;
  bool base_moving_at_end = false;
  double last_x = 0, last_y = 0;
  int finished_calls = 0;

  void planned(const supervisor::MissionPlan& p) override {
    plan_goal = p.goal_pddl;
    plan_steps = p.plan.steps.size();
  }
  void state_entered(std::string_view state, std::string_view, supervisor::Duration) override {
    states.emplace_back(state);
  }
  void world_changed(const robot::RobotState& w, supervisor::Duration) override {
    last_x = w.pose.at.x;
    last_y = w.pose.at.y;
  }
  void finished(const MissionReport&) override { ++finished_calls; }
};

bool has(const std::vector<std::string>& facts, const std::string& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}

MissionReport run(const std::string& goal, std::vector<std::string> faults = {}, Recorder* rec = nullptr,
                  int max_replans = 0) {
  MissionOptions o;
  o.robot = midas::robot::simulated_robot();
  o.faults = std::move(faults);
  o.max_replans = max_replans;  // these tests see the first failure; replan_test.cpp the replans
  Mission mission(kSam, o);
  Recorder local;
  return mission.run(goal, rec ? *rec : local);
}

TEST(Mission, TheSeedsScenarioBringsTheMigralgineFromTheTableToPt5) {
  Recorder rec;
  MissionReport r = run("bring migralgine to the person", {}, &rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_EQ(r.goal_pddl, "(position migralgine pt5)");
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt5 abm)"));
  EXPECT_FALSE(has(r.final_facts, "(in-scene migralgine table)"));
  // The seed's plan shape: to the table, grasp, along the corridor pt3, pt4, to the person.
  EXPECT_EQ(r.plan_length, 14u);
  ASSERT_FALSE(rec.states.empty());
  EXPECT_EQ(rec.states.front(), "arm-position-for-transportation ptr3 rotr3 ptrt rotrt");
  EXPECT_EQ(rec.states.back(), "PlanCompleted");
  EXPECT_NE(std::find(rec.states.begin(), rec.states.end(), "move-mobile-base pt3 pt4 ptrt rotrt abm"), rec.states.end());
  // One state per step, the second stage of arm-position-in-front-of-object (the base's approach
  // comes first: 0 m, the migralgine is within reach), PlanCompleted.
  EXPECT_EQ(rec.states.size(), r.plan_length + 2);
  EXPECT_NE(std::find(rec.states.begin(), rec.states.end(),
                      "arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]"),
            rec.states.end());
  EXPECT_EQ(r.final_state, "PlanCompleted");
  EXPECT_GT(r.distance_driven_m, 5.0);
  EXPECT_GT(r.simulated, std::chrono::seconds(30));  // 0.2 m/s over several metres
  EXPECT_EQ(rec.finished_calls, 1);
}

TEST(Mission, TheSamePddlGoalGivesTheSameRun) {
  MissionReport a = run("bring migralgine to the person");
  MissionReport b = run("(position migralgine pt5)");
  EXPECT_EQ(b.outcome, MissionOutcome::GoalReached) << b.cause;
  EXPECT_EQ(a.plan_cost, b.plan_cost);
  EXPECT_EQ(a.simulated, b.simulated);
  EXPECT_EQ(a.final_facts, b.final_facts);
}

TEST(Mission, HandsAnItemToThePersonsMouth) {
  MissionReport r = run("hand migralgine to the person");
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(person-holds migralgine)"));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt5 abm)"));
  EXPECT_FALSE(has(r.final_facts, "(clamp-holds migralgine)"));
}

TEST(Mission, MovesAnItemBetweenScenesInOtherRooms) {
  MissionReport r = run("put glass on shelf");  // kitchen counter -> bedroom shelf
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(in-scene glass shelf)"));
  EXPECT_TRUE(has(r.final_facts, "(position glass pt6)"));
  EXPECT_FALSE(has(r.final_facts, "(in-scene glass counter)"));
  EXPECT_TRUE(has(r.final_facts, "(in-scene migralgine table)"));  // nothing else moved
}

TEST(Mission, AnUnknownItemIsAnInputErrorNamingTheKnownOnes) {
  try {
    run("bring unicorn to the person");
    FAIL() << "no error";
  } catch (const InputError& e) {
    std::string text = e.format();
    EXPECT_NE(text.find("unicorn"), std::string::npos) << text;
    EXPECT_NE(text.find("the migraine tablets"), std::string::npos) << text;  // in the person's words
  }
}

// Issue 15.12: a goal that holds already is done, not an error: nothing moves.
TEST(Mission, AGoalThatAlreadyHoldsIsDoneWithNothingToDo) {
  Mission mission(kSam, simulated());
  Recorder rec;
  MissionReport r = mission.run("(in-scene migralgine table)", rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached);
  EXPECT_EQ(r.plan_length, 0u);
  EXPECT_TRUE(rec.states.empty());
  EXPECT_TRUE(r.cause.empty()) << r.cause;
  ASSERT_FALSE(r.messages.empty());
  EXPECT_NE(r.messages.back().find("nothing to do"), std::string::npos) << r.messages.back();
}

TEST(Mission, AGoalBehindAClosedDoorIsProvedUnreachable) {
  // The bedroom door (the only way to the shelf) closed in the world file, and one the arm cannot open.
  midas::testing::SamCopy sam("bedroom-door", "open: false, openable: false");
  const std::string& dir = sam.dir();
  Mission mission(dir, simulated());
  Recorder rec;
  MissionReport r = mission.run("put glass on shelf", rec);
  EXPECT_EQ(r.outcome, MissionOutcome::Unsolvable);
  EXPECT_TRUE(r.final_facts.empty());  // nothing was executed
  EXPECT_TRUE(rec.states.empty());
  EXPECT_NE(r.cause.find("no plan"), std::string::npos) << r.cause;
  EXPECT_NE(r.cause.find("the bedroom door is closed and I cannot open it"), std::string::npos) << r.cause;
  // The other rooms are still served.
  EXPECT_EQ(mission.run("bring migralgine to the person", rec).outcome, MissionOutcome::GoalReached);
}

// --- Faults, with no replan allowed: each ends in PlanFailed with the state and the cause named,
// the robot stopped.

void expect_failed(const MissionReport& r, const std::string& state_prefix, const std::string& cause_part,
                   MissionOutcome outcome = MissionOutcome::GoalNotReached) {
  EXPECT_EQ(r.outcome, outcome);
  EXPECT_EQ(r.final_state, "PlanFailed");
  EXPECT_EQ(r.failed_state.rfind(state_prefix, 0), 0u) << r.failed_state;
  EXPECT_NE(r.cause.find(cause_part), std::string::npos) << r.cause;
  EXPECT_FALSE(has(r.final_facts, "(position migralgine pt5)"));
}

TEST(MissionFaults, AClosedDoorWithNoWayRoundStopsTheBaseInFrontOfIt) {
  MissionReport r = run("bring migralgine to the person", {"door-closed=kitchen-door"});
  expect_failed(r, "move-through-door pt2 pt3 kitchen-door", "Base_MoveFailed");
  EXPECT_NE(r.cause.find("kitchen-door"), std::string::npos) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(clamp-holds migralgine)"));  // it had grasped it, still holds it
}

TEST(MissionFaults, TheArmFailingEndsTheMissionInTheArmsState) {
  MissionReport r = run("bring migralgine to the person", {"arm-fails"});
  expect_failed(r, "arm-position-for-transportation", "Manus_ArmCommandFailed");
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt1 abm)"));  // never left the dock
}

TEST(MissionFaults, AMissingObjectIsNotFoundByTheCamera) {
  MissionReport r = run("bring migralgine to the person", {"object-missing=migralgine"});
  expect_failed(r, "choose-object-in-scene table migralgine", "Camera_ObjectNotFound");
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt2 abm)"));
}

TEST(MissionFaults, ASilentBaseEndsByTheStatesTimeOut) {
  MissionReport r = run("bring migralgine to the person", {"silent=base"});
  expect_failed(r, "move-mobile-base pt1 pt2", "time-out");
  EXPECT_GE(r.simulated, std::chrono::seconds(300));  // the move's time-out
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt1 abm)"));
}

TEST(MissionFaults, TheEmergencyStopStopsTheRobotWhereItIs) {
  Recorder rec;
  MissionReport r = run("bring migralgine to the person", {"emergency-stop@40"}, &rec);
  expect_failed(r, "move-through-door pt2 pt3 kitchen-door", "User_EmergencyStop", MissionOutcome::Stopped);
  // At 40 s the base drives from pt2 through the kitchen door to pt3 (3.5, 4.0): it stops at
  // once, short of pt3 (and far from pt4).
  EXPECT_GT(std::hypot(rec.last_x - 3.5, rec.last_y - 4.0), 0.3);
  EXPECT_GT(std::hypot(rec.last_x - 9.0, rec.last_y - 4.0), 0.5);
  EXPECT_LT(r.simulated, std::chrono::milliseconds(40100));
}

TEST(MissionFaults, AFaultNamingAnUnknownDoorIsAnInputError) {
  EXPECT_THROW(run("bring migralgine to the person", {"door-closed=garage-door"}), InputError);
}

// --- Faults given in the world file (`faults:`), as --fault's.

// A copy of examples/sam whose world file ends with `extra` (a `faults:` list).
class WorldFileFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("midas-world-faults-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    for (const auto& f : std::filesystem::directory_iterator(kSam))  // every file of the package
      if (f.is_regular_file()) std::filesystem::copy_file(f.path(), dir_ / f.path().filename());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Appends to the world file; returns the line of its first appended line.
  int append(const std::string& extra) {
    std::string path = (dir_ / "world.yaml").string();
    std::string text = read_file(path);
    int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    write_file_atomically(path, text + extra);
    return line;
  }
  MissionReport run(const std::string& goal, std::vector<std::string> faults = {}) {
    MissionOptions o;
    o.robot = midas::robot::simulated_robot();
    o.faults = std::move(faults);
    o.max_replans = 0;
    Mission mission(dir_.string(), o);
    Recorder rec;
    return mission.run(goal, rec);
  }
  std::string world_file() const { return (dir_ / "world.yaml").string(); }
  std::filesystem::path dir_;
};

TEST_F(WorldFileFaults, AFaultInTheWorldFileEndsAsThatFaultDoes) {
  append("faults:\n  - arm-fails\n");
  MissionReport r = run("bring migralgine to the person");
  expect_failed(r, "arm-position-for-transportation", "Manus_ArmCommandFailed");
  EXPECT_NE(r.cause.find("fault arm-fails took effect at 0.000 s"), std::string::npos) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt1 abm)"));  // never left the dock
}

TEST_F(WorldFileFaults, TheWorldFilesFaultsAndTheCommandLinesHappenTogether) {
  append("faults:\n  - emergency-stop@40\n");
  MissionReport r = run("bring migralgine to the person", {"door-closed=bedroom-door@5"});
  expect_failed(r, "move-through-door pt2 pt3 kitchen-door", "User_EmergencyStop", MissionOutcome::Stopped);
  EXPECT_NE(r.cause.find("fault door-closed=bedroom-door@5 took effect at 5.000 s"), std::string::npos) << r.cause;
  EXPECT_NE(r.cause.find("fault emergency-stop@40 took effect at 40.000 s"), std::string::npos) << r.cause;
}

TEST_F(WorldFileFaults, ABadFaultNamesTheWorldFilesLineAndColumn) {
  int line = append("faults:\n  - arm-fails\n  - door-closed=garage-door@3\n  - object-missing=aspirin\n");
  try {
    run("bring migralgine to the person", {"silent=wheels"});
    FAIL() << "a bad fault was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 3u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].where.file, world_file());
    EXPECT_EQ(e.diagnostics()[0].where.line, line + 2);
    EXPECT_EQ(e.diagnostics()[0].where.column, 5);
    EXPECT_NE(e.diagnostics()[0].message.find("fault 'door-closed=garage-door@3': unknown door 'garage-door' (known: "),
              std::string::npos)
        << e.diagnostics()[0].message;
    EXPECT_EQ(e.diagnostics()[1].where.line, line + 3);
    EXPECT_NE(e.diagnostics()[1].message.find("unknown item 'aspirin'"), std::string::npos);
    EXPECT_EQ(e.diagnostics()[2].where.file, "--fault");  // the command line's, as before
    EXPECT_NE(e.diagnostics()[2].message.find("unknown component 'wheels'"), std::string::npos);
    // Printed as the other world file errors are: world.yaml:LINE:COL: error: ...
    EXPECT_NE(std::string(e.what()).find(world_file() + ":" + std::to_string(line + 2) + ":5: error: fault "),
              std::string::npos)
        << e.what();
  }
}

TEST_F(WorldFileFaults, WithARobotThatTakesNoFaultsTheWorldFilesFaultsAreAnError) {
  int line = append("faults:\n  - arm-fails\n");
  MissionOptions o;
  o.robot = std::make_shared<RobotWithoutFaults>();
  try {
    Mission mission(dir_.string(), o);
    FAIL() << "faults accepted with a broker";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.file, world_file());
    EXPECT_EQ(e.diagnostics()[0].where.line, line + 1);
    EXPECT_NE(e.diagnostics()[0].message.find("this test's robot takes no faults"),
              std::string::npos)
        << e.diagnostics()[0].message;
  }
}

}  // namespace
