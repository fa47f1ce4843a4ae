// Replanning when the world disagrees (issue 6), on the SAM apartment: a door found closed leads
// to a detour or to opening it, an item not where it was believed to a search of the other
// scenes, an impossible goal to a safe stop with the reason in words, and the replan limit is
// honoured. Every test checks the final world, not only the outcome.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "common/files.hpp"
#include "robot/sim_world.hpp"
#include "supervisor/mission.hpp"
#include "../support/simulated_mission.hpp"
#include "../support/sam_copy.hpp"

namespace {

using namespace midas;
using supervisor::Mission;
using supervisor::MissionOptions;
using supervisor::MissionOutcome;
using supervisor::MissionReport;

const std::string& kSam = midas::testing::kSamDir;

struct Recorder : supervisor::MissionObserver {
  std::vector<std::string> states;
  std::vector<std::string> replans;  // "attempt: reason"
  std::vector<std::string> failed_replans;  // "attempt: reason: why [awaited door]"
  int plans = 0;
  double last_x = 0, last_y = 0;
  bool base_moving = false;

  void planned(const supervisor::MissionPlan&) override { ++plans; }
  void replanned(std::string_view reason, int attempt, const supervisor::MissionPlan& p) override {
    replans.push_back(std::to_string(attempt) + ": " + std::string(reason));
    planned(p);
  }
  void replan_failed(std::string_view reason, int attempt, std::string_view why, std::string_view door) override {
    failed_replans.push_back(std::to_string(attempt) + ": " + std::string(reason) + ": " + std::string(why) + " [" +
                             std::string(door) + "]");
  }
  void state_entered(std::string_view state, std::string_view, supervisor::Duration) override {
    states.emplace_back(state);
  }
  void world_changed(const robot::RobotState& w, supervisor::Duration) override {
    last_x = w.pose.at.x;
    last_y = w.pose.at.y;
    closed_now.clear();
    for (const auto& [door, open] : w.doors)
      if (!open) closed_doors.insert(door), closed_now.insert(door);
  }
  std::set<std::string> closed_doors;  // seen closed at some tick
  std::set<std::string> closed_now;    // closed at the last tick
  bool visited(const std::string& prefix) const {
    return std::any_of(states.begin(), states.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
  }
};

bool has(const std::vector<std::string>& facts, const std::string& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

using midas::testing::SamCopy;

MissionReport run(const std::string& dir, const std::string& goal, std::vector<std::string> faults, Recorder& rec,
                  int max_replans = 3, std::string trace = "") {
  MissionOptions o;
  o.robot = midas::robot::simulated_robot();
  o.faults = std::move(faults);
  o.max_replans = max_replans;
  o.trace_path = std::move(trace);
  Mission mission(dir, o);
  return mission.run(goal, rec);
}

// The living-door slow to open (10 minutes): the robot drives round rather than open it.
const std::string kSlowToOpen = "open: true, opening_time: 600";
const std::string kSensedSlowToOpen = "open: true, sensor: true, opening_time: 600";

// The migralgine brought in a copy of the SAM flat where `door` has `fields` in place of its
// "open: true" (a sensor, a door the arm cannot open, one slow to open), under `faults`.
MissionReport bring_with_door(const std::string& door, const std::string& fields, std::vector<std::string> faults,
                              Recorder& rec, MissionOptions o = {}) {
  SamCopy sam(door, fields);
  o = midas::testing::simulated(std::move(o));
  o.faults = std::move(faults);
  Mission mission(sam.dir(), o);
  return mission.run("bring migralgine to the person", rec);
}

TEST(Replan, NoReplanWhenTheWorldAgrees) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(r.replans.empty());
  EXPECT_EQ(rec.plans, 1);
  EXPECT_EQ(r.plan_length, 14u);  // the seed's plan, doors or not
  EXPECT_FALSE(rec.visited("open-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
}

// The living-room door closes while the robot drives along the corridor; opening it would take
// longer (here) than the way round through the hall, so the new plan drives round.
TEST(Replan, ADoorClosedMidRouteLeadsToADetour) {
  Recorder rec;
  MissionReport r = bring_with_door("living-door", kSlowToOpen, {"door-closed=living-door@40"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the living-door is closed");
  EXPECT_EQ(r.replans[0].failed_state.rfind("move-through-door pt4 pt5 living-door", 0), 0u) << r.replans[0].failed_state;
  ASSERT_EQ(rec.replans.size(), 1u);
  EXPECT_EQ(rec.replans[0], "1: the living-door is closed");
  EXPECT_FALSE(rec.visited("open-door"));
  EXPECT_TRUE(rec.visited("move-through-door pt9 pt5 hall-living-door"));  // through the hall
  EXPECT_EQ(rec.states.back(), "PlanCompleted");
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt5 abm)"));
  EXPECT_GT(r.replans[0].latency_seconds, 0.0);
}

// The kitchen door is closed from the start: the robot learns it in front of the door, with the
// migralgine in its gripper, and there is no other way out of the kitchen: it pushes it open.
TEST(Replan, ADoorClosedWithNoDetourIsOpened) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"door-closed=kitchen-door"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the kitchen-door is closed");
  EXPECT_TRUE(rec.visited("open-door kitchen-door here")) << "the arm opens it from where the base stopped";
  EXPECT_TRUE(rec.visited("move-through-door here pt3 kitchen-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_FALSE(has(r.final_facts, "(clamp-holds migralgine)"));
  // What the display showed, in the person's words (words.yaml).
  EXPECT_TRUE(std::find(r.messages.begin(), r.messages.end(), "Opening the kitchen door") != r.messages.end());
}

// The migralgine is really on the counter: not found on the table, the robot looks on the
// nearest other scene, finds it there and brings it.
TEST(Replan, AnObjectMovedIsSearchedForInTheOtherScenes) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"object-moved=migralgine:counter"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the migralgine is not on the table; looking on the counter");
  EXPECT_TRUE(rec.visited("choose-object-in-scene table migralgine"));
  EXPECT_TRUE(rec.visited("choose-object-in-scene counter migralgine"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(in-scene glass counter)"));  // the glass stayed
}

// On the shelf: the counter (nearer) is tried first, then the shelf.
TEST(Replan, TheOtherScenesAreSearchedNearestFirst) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"object-moved=migralgine:shelf"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 2u);
  EXPECT_EQ(r.replans[0].reason, "the migralgine is not on the table; looking on the counter");
  EXPECT_EQ(r.replans[1].reason, "the migralgine is not on the counter; looking on the shelf");
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(in-scene book shelf)"));
}

// The kitchen door closed and one the arm cannot open: the robot stops in front of it, holding the
// migralgine, and says why.
TEST(Replan, AnImpossibleGoalStopsSafelyWithTheReason) {
  Recorder rec;
  MissionReport r = bring_with_door("kitchen-door", "open: true, openable: false", {"door-closed=kitchen-door"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::Unsolvable);
  EXPECT_EQ(r.cause, "the kitchen door is closed and I cannot open it");
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages.back(), "I have stopped: the kitchen door is closed and I cannot open it");
  EXPECT_EQ(r.replans.size(), 1u);
  ASSERT_EQ(rec.failed_replans.size(), 1u);  // told as it happens, before the mission ends
  EXPECT_EQ(rec.failed_replans[0], "1: the kitchen-door is closed: the kitchen door is closed and I cannot open it []");
  EXPECT_TRUE(has(r.final_facts, "(clamp-holds migralgine)"));
  EXPECT_FALSE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_GT(rec.last_y, 4.65);  // still in the kitchen, in front of the door
  EXPECT_FALSE(rec.visited("open-door"));
}

// The same door with a sensor: the robot learns at once that it closed, stops before it sets off
// for the table, and waits for someone to open it; reported open at 100 s, it plans again and
// brings the migralgine.
TEST(Replan, StoppedByAClosedSensedDoorItWaitsForItToBeOpened) {
  Recorder rec;
  MissionReport r = bring_with_door("kitchen-door", "open: true, openable: false, sensor: true",
                                    {"door-closed=kitchen-door", "door-opened=kitchen-door@100"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 2u);
  EXPECT_EQ(r.replans[0].reason, "the kitchen-door was reported closed");
  EXPECT_EQ(r.replans[1].reason, "the kitchen-door was reported open");
  EXPECT_TRUE(std::find(r.messages.begin(), r.messages.end(),
                        "I am waiting for the kitchen door to be opened: I cannot open it myself") != r.messages.end());
  EXPECT_GT(r.simulated, std::chrono::seconds(100));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_FALSE(rec.closed_now.count("kitchen-door"));
}

// Nobody opens it: after MissionOptions::door_wait the robot stops and says why, where it waited.
TEST(Replan, AWaitForADoorThatStaysClosedEndsWithTheReason) {
  Recorder rec;
  MissionOptions o;
  o.robot = midas::robot::simulated_robot();
  o.door_wait = std::chrono::seconds(30);
  MissionReport r =
      bring_with_door("kitchen-door", "open: true, openable: false, sensor: true", {"door-closed=kitchen-door"}, rec, o);
  EXPECT_EQ(r.outcome, MissionOutcome::Unsolvable);
  EXPECT_EQ(r.cause, "the kitchen door is closed and I cannot open it");
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(r.messages.back(), "I have stopped: the kitchen door is closed and I cannot open it");
  ASSERT_EQ(rec.failed_replans.size(), 1u);
  EXPECT_EQ(rec.failed_replans[0],
            "1: the kitchen-door was reported closed: the kitchen door is closed and I cannot open it [kitchen-door]");
  EXPECT_GE(r.simulated, std::chrono::seconds(30));
  EXPECT_LT(r.simulated, std::chrono::seconds(40));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt1 abm)"));  // it never set off
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt2)"));
}

// Missing everywhere: each scene is looked in once, then the robot says so.
TEST(Replan, AnItemFoundNowhereStopsWithTheScenesLookedIn) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"object-missing=migralgine"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::Unsolvable);
  EXPECT_EQ(r.cause, "I cannot find the migralgine: it is not on the table, the counter or the shelf");
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt6 abm)"));  // at the shelf, looked there last
  EXPECT_FALSE(has(r.final_facts, "(clamp-holds migralgine)"));
}

TEST(Replan, TheReplanLimitIsHonoured) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"object-missing=migralgine"}, rec, 1);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalNotReached);
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(rec.plans, 2);
  EXPECT_TRUE(contains(r.cause, "I tried 2 plans and stopped: the migralgine is not on the counter")) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt7 abm)"));  // at the counter, the second plan's scene
  EXPECT_FALSE(rec.visited("choose-object-in-scene shelf"));
  ASSERT_FALSE(r.messages.empty());
  EXPECT_TRUE(contains(r.messages.back(), "I tried 2 plans")) << r.messages.back();
}

TEST(Replan, NoReplansAllowedStopsAtTheFirstFailure) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"door-closed=kitchen-door"}, rec, 0);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalNotReached);
  EXPECT_TRUE(r.replans.empty());
  EXPECT_TRUE(contains(r.cause, "I tried 1 plan and stopped: the kitchen-door is closed")) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(clamp-holds migralgine)"));
}

TEST(Replan, EachPlanHasItsTraceFile) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("midas-replan-trace-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"door-closed=kitchen-door"}, rec, 3,
                        (dir / "run.jsonl").string());
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(fs::exists(dir / "run.jsonl"));
  ASSERT_TRUE(fs::exists(dir / "run.replan-1.jsonl"));
  EXPECT_TRUE(contains(read_file((dir / "run.replan-1.jsonl").string()), "open-door kitchen-door here"));
  fs::remove_all(dir);
}

// The living-room door has a contact sensor. It closes while the robot drives out of the
// kitchen: the sensor's report breaks the rest of the plan, so the drive stops at once and the
// new plan goes round through the hall from where the robot stands; it never drives to the
// closed door. Without the sensor the same fault is found at the door, later and farther.
TEST(Replan, ADoorSensorsReportStopsTheDriveAndReplansFromWhereItStands) {
  Recorder rec, blind_rec;
  MissionReport r = bring_with_door("living-door", kSensedSlowToOpen, {"door-closed=living-door@40"}, rec);
  MissionReport b = bring_with_door("living-door", kSlowToOpen, {"door-closed=living-door@40"}, blind_rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the living-door was reported closed");
  EXPECT_EQ(r.replans[0].failed_state.rfind("move-through-door pt2 pt3 kitchen-door", 0), 0u) << r.replans[0].failed_state;
  EXPECT_FALSE(rec.visited("move-through-door pt4 pt5 living-door"));
  EXPECT_TRUE(rec.visited("move-through-door pt9 pt5 hall-living-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(rec.closed_doors.count("living-door"));
  EXPECT_GT(r.replans[0].latency_seconds, 0.0);
  // The blind robot met the door and turned back: a longer way and a later arrival.
  ASSERT_EQ(b.outcome, MissionOutcome::GoalReached) << b.cause;
  EXPECT_EQ(b.replans.at(0).reason, "the living-door is closed");
  EXPECT_LT(r.distance_driven_m, b.distance_driven_m);
  EXPECT_LT(r.simulated, b.simulated);
}

// The living-room door closes while the arm is grasping at the table. The grasp goes on (an arm
// is not stopped halfway for a door across the flat); the next action is refused at its entry,
// and the robot replans from the table before it moves.
TEST(Replan, AWorldChangeDuringAnArmActionRefusesTheNextActionAndReplans) {
  Recorder rec;
  MissionReport r = bring_with_door("living-door", kSensedSlowToOpen, {"door-closed=living-door@20"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the living-door was reported closed");
  const std::string& refused = r.replans[0].failed_state;
  EXPECT_TRUE(refused.rfind("move-mobile-base", 0) != 0 && refused.rfind("move-through-door", 0) != 0) << refused;
  // What the first plan's actions achieved is kept: the camera is not asked again.
  EXPECT_EQ(std::count_if(rec.states.begin(), rec.states.end(),
                          [](const std::string& s) { return s.rfind("choose-object-in-scene table migralgine", 0) == 0; }),
            1);
  EXPECT_FALSE(rec.visited("move-through-door pt4 pt5 living-door"));
  EXPECT_TRUE(rec.visited("move-through-door pt9 pt5 hall-living-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
}

// A door the plan does not cross closes: the sensor's report changes nothing.
TEST(Replan, AWorldChangeThatTheRestOfThePlanDoesNotMindIsNoReplan) {
  Recorder rec;
  MissionReport r = bring_with_door("bedroom-door", "open: true, sensor: true", {"door-closed=bedroom-door@20"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(r.replans.empty());
  EXPECT_EQ(r.plan_length, 14u);
  EXPECT_TRUE(rec.closed_doors.count("bedroom-door"));  // the fault did happen
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
}

// The next arm command fails (a grasp that missed, a pose not reached): the robot plans again from
// the arm's actual state and carries on.
TEST(Replan, AnArmFailureIsPlannedAroundFromTheArmsActualState) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"arm-fails"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_TRUE(contains(r.replans[0].reason, "the arm failed")) << r.replans[0].reason;
  EXPECT_EQ(r.replans[0].failed_state.rfind("arm-position-for-transportation", 0), 0u) << r.replans[0].failed_state;
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
}

// The living-room door closes while the robot drives out of the kitchen (its sensor reports it:
// the robot turns towards the hall), then opens again while the robot is on that detour. The way
// through the living-door is now much shorter: the drive stops and the robot goes back to it.
TEST(Replan, ADoorReopenedDuringADetourLeadsBackToTheShortWay) {
  Recorder rec, detour_rec;
  MissionReport r = bring_with_door("living-door", kSensedSlowToOpen,
                                    {"door-closed=living-door@40", "door-opened=living-door@42"}, rec);
  MissionReport detour = bring_with_door("living-door", kSensedSlowToOpen, {"door-closed=living-door@40"}, detour_rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 2u);
  EXPECT_EQ(r.replans[0].reason, "the living-door was reported closed");
  EXPECT_EQ(r.replans[1].reason.rfind("the living-door was reported open: a plan ", 0), 0u) << r.replans[1].reason;
  EXPECT_TRUE(rec.visited("move-through-door pt4 pt5 living-door"));
  EXPECT_FALSE(rec.visited("move-through-door pt9 pt5 hall-living-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(rec.closed_doors.count("living-door"));
  EXPECT_FALSE(rec.closed_now.count("living-door"));
  // Back to the short way: less driving and an earlier arrival than the detour.
  ASSERT_EQ(detour.outcome, MissionOutcome::GoalReached) << detour.cause;
  EXPECT_LT(r.distance_driven_m, detour.distance_driven_m);
  EXPECT_LT(r.simulated, detour.simulated);
}

// A door reopened when the plan made without it is about as short as the way through it: no
// replan. Here the living-door reopens when the robot, on its detour, is halfway to the hall:
// going back would save less than MissionOptions::reopen_saving_s.
TEST(Replan, ADoorReopenedWhenItSavesLittleIsNoReplan) {
  Recorder rec;
  MissionReport r = bring_with_door("living-door", kSensedSlowToOpen,
                                    {"door-closed=living-door@40", "door-opened=living-door@50"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the living-door was reported closed");
  EXPECT_TRUE(rec.visited("move-through-door pt9 pt5 hall-living-door"));
  EXPECT_FALSE(rec.closed_now.count("living-door"));
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt5 abm)"));
}

// A remote control lies in the living room, 3.5 m ahead of the hall's waypoint pt9 and across the
// hall-living-door, which is closed (the robot does not know it): the base's approach, the first
// stage of arm-position-in-front-of-object, stops in front of the door (Base_ApproachFailed with
// the door). Replanned like a failed drive: the door is believed closed, the new plan's approach
// goes round through the corridor and the living-door, and the remote reaches the person.
TEST(Replan, AnApproachStoppedByAClosedDoorIsReplannedLikeAFailedDrive) {
  SamCopy sam;
  sam.replace("scenes:                # where things lie; the base works at a scene from its waypoint\n",
              "scenes:\n"
              "  - name: sideboard\n"
              "    waypoint: pt9\n"
              "    approach: {position: ptr8, rotation: rotr8, xyz: [0.45, 0.00, 0.55], rpy: [0, 1.2, 0]}\n");
  sam.replace("items:\n", "items:\n"
                          "  - name: remote\n"
                          "    scene: sideboard\n"
                          "    approach: {position: ptr9, rotation: rotr9, xyz: [0.60, 0.00, 0.60], rpy: [0, 1.571, 0]}\n"
                          "    at: [3.5, -0.5, 0.6]\n");
  Recorder rec;
  MissionReport r = run(sam.dir(), "bring remote to the person", {"door-closed=hall-living-door"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_EQ(r.replans[0].reason, "the hall-living-door is closed");
  EXPECT_EQ(r.replans[0].failed_state.rfind("arm-position-in-front-of-object remote", 0), 0u) << r.replans[0].failed_state;
  EXPECT_TRUE(has(r.final_facts, "(position remote pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(mobile-base pt5 abm)"));
  EXPECT_TRUE(rec.closed_doors.count("hall-living-door"));
  EXPECT_FALSE(rec.visited("open-door"));
}

// Two items to one place: the clamp holds one item at a time, so each is fetched on its own trip
// and both end where asked (the domain once let the clamp open on a held item, which the
// simulated gripper then dropped where it stood).
TEST(Replan, TwoItemsToOnePlaceBothArrive) {
  Recorder rec;
  MissionReport r = run(kSam, "(and (position migralgine pt5) (position glass pt5))", {}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(r.replans.empty()) << r.replans.front().reason;
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(position glass pt5)"));
}

// A domain that promises what the robot does not do (here the old SAM domain, whose open-clamp
// kept a held item in the clamp while the simulated gripper let it fall): the plan runs to its
// end with the goal unmet. That is a reason to plan again from the world as it is, with the unmet
// goal fact named; here the new plan proves that nothing can pick the fallen tablets up again.
TEST(Replan, AGoalUnmetAtThePlansEndIsPlannedAgain) {
  SamCopy sam;
  sam.replace_in("domain.pddl", "(and (not-clamp-open) (clamp-empty))", "(not-clamp-open)");
  Recorder rec;
  MissionReport r = run(sam.dir(), "(and (position migralgine pt5) (position glass pt5))", {}, rec);
  ASSERT_EQ(r.replans.size(), 1u) << r.cause;
  EXPECT_EQ(r.replans[0].reason,
            "every action of the plan was carried out, yet the goal does not hold: (position migralgine pt5)");
  ASSERT_EQ(rec.failed_replans.size(), 1u);
  EXPECT_EQ(r.outcome, MissionOutcome::Unsolvable) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(position glass pt5)"));
  EXPECT_FALSE(has(r.final_facts, "(position migralgine pt5)"));
}

// After a replan, a failure is explained by the event that caused it, at its time: the
// executor's clock starts again at each plan while the robot's goes on.
TEST(Replan, AnEmergencyAfterAReplanIsReportedAsTheCause) {
  Recorder rec;
  MissionReport r = run(kSam, "bring migralgine to the person", {"arm-fails@20", "emergency-stop@30"}, rec);
  ASSERT_EQ(r.replans.size(), 1u) << r.cause;
  EXPECT_EQ(r.outcome, MissionOutcome::Stopped);
  EXPECT_FALSE(contains(r.cause, "time-out")) << r.cause;
  EXPECT_FALSE(contains(r.cause, "longer than its limit")) << r.cause;
  EXPECT_TRUE(contains(r.cause, "(at 30")) << r.cause;
}

// The caddy package: the home's motorised kitchen door is stuck (Door_Jammed observes
// door_stuck). The replan believes it closed for good, so the new plan goes round through the
// dining room instead of opening it again until the replan limit.
TEST(Replan, ADoorFoundStuckIsNotOpenedAgain) {
  Recorder rec;
  MissionReport r = run(std::string(MIDAS_SOURCE_DIR) + "/examples/caddy", "help me make tea",
                        {"door-stuck=kitchen-door"}, rec);
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  ASSERT_EQ(r.replans.size(), 1u) << r.cause;
  EXPECT_EQ(r.replans[0].reason, "the kitchen-door is stuck: it does not open");
  EXPECT_EQ(std::count_if(rec.states.begin(), rec.states.end(),
                          [](const std::string& s) { return s.rfind("open-door", 0) == 0; }),
            1);
  EXPECT_TRUE(rec.visited("drive dining stove")) << "the long way, through the dining room";
}

}  // namespace
