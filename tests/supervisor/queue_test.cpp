// Requests while the robot is busy (issue 19.3): the queue itself (bound, ids, cancel, hold, many
// at once), and on the SAM flat the next request carried on from where the robot is, a waiting
// request folded into the running one only when the planner proves it cheaper, an urgent one
// preempting safely, and the emergency stop never delayed or swallowed by any of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "planner/planner.hpp"
#include "pddl/parser.hpp"
#include "common/files.hpp"
#include "supervisor/mission.hpp"
#include "supervisor/request_queue.hpp"
#include "../support/simulated_mission.hpp"
#include "../support/sam_copy.hpp"

namespace {

using namespace midas;
using supervisor::Mission;
using supervisor::MissionOutcome;
using supervisor::MissionReport;
using supervisor::QueuedRequest;
using supervisor::RequestQueue;

const std::string& kSam = midas::testing::kSamDir;

bool has(const std::vector<std::string>& facts, const std::string& f) {
  return std::find(facts.begin(), facts.end(), f) != facts.end();
}
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- The queue alone.

TEST(RequestQueue, IsBoundedAndGivesEachRequestItsOwnId) {
  RequestQueue q(2);
  auto a = q.add("bring book to me", "", false);
  auto b = q.add("bring glass to me", "", false);
  ASSERT_TRUE(a && b);
  EXPECT_LT(a->id, b->id);
  EXPECT_FALSE(q.add("bring migralgine to me", "", false)) << "a third beyond the bound of 2";
  EXPECT_EQ(q.waiting().size(), 2u);
  int started = q.next_id();  // a request started at once shares the ids
  EXPECT_GT(started, b->id);
}

TEST(RequestQueue, CancelsByIdAndSaysWhenNoSuchRequestWaits) {
  RequestQueue q(4);
  auto a = q.add("bring book to me", "", false);
  auto b = q.add("bring glass to me", "", false);
  EXPECT_FALSE(q.cancel(999));
  EXPECT_FALSE(q.cancel(0));
  EXPECT_TRUE(q.cancel(a->id));
  EXPECT_FALSE(q.cancel(a->id)) << "cancelled twice";
  ASSERT_EQ(q.waiting().size(), 1u);
  EXPECT_EQ(q.waiting()[0].id, b->id);
}

TEST(RequestQueue, AnUrgentRequestGoesFirstAndAHeldQueueStartsNothing) {
  RequestQueue q(4);
  q.add("bring book to me", "", false);
  auto urgent = q.add("stop and come to me", "", true);
  auto next = q.take_next();
  ASSERT_TRUE(next);
  EXPECT_EQ(next->id, urgent->id);
  EXPECT_TRUE(q.hold());
  EXPECT_TRUE(q.held());
  EXPECT_FALSE(q.take_next());
  EXPECT_FALSE(q.take_urgent());
  EXPECT_FALSE(q.first_after(0)) << "a held queue offers nothing to merge either";
  q.resume();
  EXPECT_TRUE(q.take_next());
  EXPECT_FALSE(q.hold()) << "an empty queue holds nothing";
}

TEST(RequestQueue, ManyRequestsAtOnceFromManyThreads) {
  RequestQueue q(500);
  std::atomic<int> refused{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 100; ++i)
        if (!q.add("bring book to me", "", false)) ++refused;
    });
  for (auto& t : threads) t.join();
  auto waiting = q.waiting();
  EXPECT_EQ(waiting.size(), 500u);
  EXPECT_EQ(refused, 300);
  std::set<int> ids;
  for (const QueuedRequest& r : waiting) ids.insert(r.id);
  EXPECT_EQ(ids.size(), 500u) << "every id once";
}

// ---- On the SAM flat.

struct Watch : supervisor::MissionObserver {
  std::vector<MissionReport> reports;
  std::vector<std::string> next, merges, preempts, replans;
  // Called at every tick with the simulated time in seconds.
  std::function<void(double)> at_tick;
  double x = 0, y = 0;
  std::string waypoint;
  void finished(const MissionReport& r) override { reports.push_back(r); }
  void next_request(const QueuedRequest& r) override { next.push_back(r.request); }
  void merged(const QueuedRequest& r, std::string_view goal, std::string_view why) override {
    merges.push_back(r.request + " | " + std::string(goal) + " | " + std::string(why));
    if (on_merge) on_merge();
  }
  void preempted(const QueuedRequest& r) override { preempts.push_back(r.request); }
  void replanned(std::string_view reason, int, const supervisor::MissionPlan& p) override {
    replans.emplace_back(reason);
    planned(p);
  }
  void world_changed(const robot::RobotState& w, supervisor::Duration t) override {
    x = w.pose.at.x;
    y = w.pose.at.y;
    waypoint = w.waypoint;
    if (at_tick) at_tick(std::chrono::duration<double>(t).count());
  }
  std::function<void()> on_merge;
};

supervisor::MissionOptions with_queue(std::shared_ptr<RequestQueue> q) {
  supervisor::MissionOptions o = midas::testing::simulated();
  o.queue = std::move(q);
  return o;
}

void queue_request(Mission& m, RequestQueue& q, const std::string& text) {
  Mission::Read read = m.read_request(text);
  ASSERT_TRUE(q.add(text, read.said, read.urgent));
}

// The next request starts where the last left the robot: the book is brought after the
// migraine tablets, and the world at the end has both beside the person.
TEST(QueuedMission, TheNextRequestCarriesOnFromWhereTheRobotIs) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  queue_request(m, *q, "bring book to me");
  Watch w;
  MissionReport last = m.run("bring migralgine to me", w, q->next_id());
  ASSERT_EQ(w.reports.size(), 2u);
  EXPECT_EQ(w.reports[0].outcome, MissionOutcome::GoalReached) << w.reports[0].cause;
  EXPECT_EQ(last.outcome, MissionOutcome::GoalReached) << last.cause;
  ASSERT_EQ(w.next.size(), 1u);
  EXPECT_EQ(w.next[0], "bring book to me");
  EXPECT_TRUE(w.merges.empty()) << "one gripper, both to the person: one after the other costs no more";
  EXPECT_TRUE(has(last.final_facts, "(position book pt5)"));
  EXPECT_TRUE(has(last.final_facts, "(position migralgine pt5)")) << "the same world: the tablets brought before are still there";
  EXPECT_TRUE(q->waiting().empty());
}

// The glass is to go to the kitchen table; the robot is about to leave for the kitchen: taking it
// on the same trip is cheaper, and the planner proves it.
TEST(QueuedMission, AWaitingRequestIsTakenOnTheSameTripWhenThatIsCheaper) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  queue_request(m, *q, "put glass on table");
  Watch w;
  MissionReport r = m.run("bring migralgine to me", w, q->next_id());
  ASSERT_EQ(w.merges.size(), 1u);
  EXPECT_TRUE(contains(w.merges[0], "(and (position migralgine pt5) (in-scene glass table))")) << w.merges[0];
  ASSERT_EQ(w.reports.size(), 1u) << "one request now, one report";
  EXPECT_TRUE(w.next.empty());
  EXPECT_EQ(r.outcome, MissionOutcome::GoalReached) << r.cause;
  EXPECT_TRUE(has(r.final_facts, "(position migralgine pt5)"));
  EXPECT_TRUE(has(r.final_facts, "(in-scene glass table)"));
  ASSERT_FALSE(w.replans.empty());
  EXPECT_TRUE(contains(w.replans[0], "on the same trip")) << w.replans[0];
  // The merged plan's cost against the two plans one after the other, as the planner gave them.
  ASSERT_EQ(r.replans.size(), 1u);
  EXPECT_TRUE(contains(w.merges[0], "a plan of " + std::to_string(r.plan_cost) + " s instead of")) << w.merges[0];
  EXPECT_TRUE(q->waiting().empty());
}

// Three requests given at once: each is weighed once; what is not merged runs after, in order.
TEST(QueuedMission, ManyRequestsAtOnceAreEachDoneOnce) {
  auto q = std::make_shared<RequestQueue>(8);
  Mission m(kSam, with_queue(q));
  for (const char* r : {"bring book to me", "put glass on table", "hand book to me"}) queue_request(m, *q, r);
  Watch w;
  m.run("bring migralgine to me", w, q->next_id());
  EXPECT_TRUE(q->waiting().empty());
  EXPECT_EQ(w.next.size() + w.merges.size(), 3u) << "each request started or merged, none twice";
  for (const MissionReport& r : w.reports) EXPECT_NE(r.outcome, MissionOutcome::Stopped) << r.cause;
}

// "Stop and come to me" while the base drives to the person with the tablets: the drive stops at
// once, the robot comes from where it stopped (a virtual waypoint), and then takes up the tablets'
// request again from the front of the queue.
TEST(QueuedMission, AnUrgentRequestStopsTheDriveAndTheSetAsideRequestComesBack) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  Watch w;
  bool given = false;
  w.at_tick = [&](double t) {
    if (!given && t >= 50) {  // on the corridor, between pt3 and pt4
      given = true;
      queue_request(m, *q, "stop and come to me");
    }
  };
  MissionReport last = m.run("bring migralgine to me", w, q->next_id());
  ASSERT_EQ(w.preempts.size(), 1u);
  ASSERT_EQ(w.reports.size(), 3u);
  EXPECT_EQ(w.reports[0].outcome, MissionOutcome::GoalNotReached);
  EXPECT_TRUE(contains(w.reports[0].cause, "set aside for an urgent request")) << w.reports[0].cause;
  EXPECT_TRUE(contains(w.reports[0].failed_state, "move-mobile-base pt3 pt4")) << w.reports[0].failed_state;
  EXPECT_EQ(w.reports[1].outcome, MissionOutcome::GoalReached) << w.reports[1].cause;
  EXPECT_TRUE(has(w.reports[1].final_facts, "(mobile-base pt5 abm)"));
  ASSERT_EQ(w.next.size(), 2u);
  EXPECT_EQ(w.next[0], "stop and come to me");
  EXPECT_EQ(w.next[1], "bring migralgine to me");
  EXPECT_EQ(last.outcome, MissionOutcome::GoalReached) << last.cause;
  EXPECT_TRUE(has(last.final_facts, "(position migralgine pt5)"));
  // The urgent plan started where the drive stopped, not at a waypoint.
  EXPECT_GT(w.reports[0].distance_driven_m, 1.0);
  EXPECT_LT(w.reports[0].distance_driven_m, w.reports[1].distance_driven_m);
}

// The same during an arm motion (the gripper brought in front of the tablets): the motion is let
// finish, the next action is refused, the arm goes to the transport pose, and then the robot comes.
TEST(QueuedMission, AnUrgentRequestDuringAnArmMotionLetsItFinishAndRefusesTheNext) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  Watch w;
  bool given = false;
  w.at_tick = [&](double t) {
    if (!given && t >= 20) {  // 18.7 s to 22.0 s: arm-position-in-front-of-object's arm stage
      given = true;
      queue_request(m, *q, "stop and come to me");
    }
  };
  MissionReport last = m.run("bring migralgine to me", w, q->next_id());
  ASSERT_EQ(w.preempts.size(), 1u);
  ASSERT_GE(w.reports.size(), 2u);
  EXPECT_TRUE(contains(w.reports[0].cause, "set aside for an urgent request")) << w.reports[0].cause;
  EXPECT_EQ(w.reports[0].failed_state, "open-clamp") << "the arm motion ran to its end; the next action was refused";
  EXPECT_LT(w.reports[0].distance_driven_m, 2.0) << "it had not left the kitchen";
  EXPECT_EQ(w.reports[1].outcome, MissionOutcome::GoalReached) << w.reports[1].cause;
  EXPECT_TRUE(has(w.reports[1].final_facts, "(mobile-base pt5 abm)"));
  EXPECT_TRUE(has(w.reports[1].final_facts, "(arm-pose ptrt rotrt)")) << "the arm in the transport pose";
  EXPECT_EQ(last.outcome, MissionOutcome::GoalReached) << last.cause;
  EXPECT_TRUE(has(last.final_facts, "(position migralgine pt5)"));
}

// An emergency stop while requests wait: the mission stops at once, nothing starts after it, and
// the waiting request is kept, held, for the person to decide.
TEST(QueuedMission, AStopWhileRequestsWaitStopsAndHoldsTheQueue) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  Watch w;
  bool pressed = false;
  w.at_tick = [&](double t) {
    if (!pressed && t >= 20) {
      pressed = true;
      queue_request(m, *q, "bring book to me");
      m.emergency_stop();
    }
  };
  MissionReport r = m.run("bring migralgine to me", w, q->next_id());
  EXPECT_EQ(r.outcome, MissionOutcome::Stopped) << r.cause;
  ASSERT_EQ(w.reports.size(), 1u);
  EXPECT_TRUE(w.next.empty()) << "nothing starts after a stop by itself";
  EXPECT_TRUE(w.merges.empty()) << "no merge weighed once the stop is pressed";
  EXPECT_TRUE(q->held());
  ASSERT_EQ(q->waiting().size(), 1u);
  EXPECT_EQ(q->waiting()[0].request, "bring book to me");
}

// The stop pressed as a merge has just been decided (the replan of both goals next): the stop
// wins, the merged request goes back to the queue, held.
TEST(QueuedMission, AStopDuringAMergeReplanStopsAndKeepsTheMergedRequest) {
  auto q = std::make_shared<RequestQueue>(4);
  Mission m(kSam, with_queue(q));
  queue_request(m, *q, "put glass on table");
  Watch w;
  w.on_merge = [&] { m.emergency_stop(); };
  MissionReport r = m.run("bring migralgine to me", w, q->next_id());
  ASSERT_EQ(w.merges.size(), 1u);
  EXPECT_EQ(r.outcome, MissionOutcome::Stopped) << r.cause;
  EXPECT_TRUE(w.next.empty());
  EXPECT_TRUE(q->held());
  ASSERT_EQ(q->waiting().size(), 1u);
  EXPECT_EQ(q->waiting()[0].request, "put glass on table");
}

// The emergency stop cancels the weighing's plannings: a search whose cancel flag is set ends at
// once, as at a time limit, whatever the problem.
TEST(QueuedMission, ACancelledPlanningEndsAtOnce) {
  pddl::Domain d = pddl::parse_domain(read_file(kSam + "/domain.pddl"), kSam + "/domain.pddl");
  pddl::Problem p = pddl::parse_problem(d, read_file(kSam + "/problem.pddl"), kSam + "/problem.pddl");
  std::atomic<bool> cancel{true};
  planner::PlannerOptions o;
  o.limits.cancel = &cancel;
  EXPECT_EQ(planner::solve(d, p, o).outcome, planner::SearchOutcome::TimeLimit);
  cancel = false;
  EXPECT_EQ(planner::solve(d, p, o).outcome, planner::SearchOutcome::PlanFound);
}

}  // namespace
