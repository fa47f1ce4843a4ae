// Requests while the robot is busy, over HTTP (docs/web.md, "Requests while busy"): a goal given
// while a mission runs is queued (202 with its id), listed, cancellable, bounded (429), started
// when the mission ends, and held after an emergency stop until the person goes on. As a user
// and as an attacker: unknown and malformed ids, the running one, another site's page, many
// requests at once.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mission_double.hpp"
#include "running_server.hpp"
#include "robot/sim_link.hpp"
#include "server/server.hpp"

namespace {

using nlohmann::json;
using midas::server::Server;
using midas::server::ServerOptions;

using midas::server::testing::body_of;
using midas::server::testing::Running;
using midas::server::testing::submit;

// A server whose queue holds `capacity` requests.
ServerOptions queue_of(std::size_t capacity) {
  ServerOptions o;
  o.queue_capacity = capacity;
  return o;
}

// Polls until `done` holds of the status; bounded, so that a hang fails the test.
json wait_status(httplib::Client& c, const std::function<bool(const json&)>& done) {
  for (int i = 0; i < 3000; ++i) {
    auto r = c.Get("/api/status");
    if (r && r->status == 200) {
      json s = body_of(r);
      if (done(s)) return s;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the status never became as awaited";
  return {};
}

TEST(ServerQueue, AGoalWhileBusyIsQueuedListedAndStartedWhenTheMissionEnds) {
  Running s(20);  // the double's mission lasts a few seconds of wall time
  auto c = s.client();
  auto first = submit(c, "bring migralgine to the person");
  ASSERT_EQ(first->status, 202) << first->body;
  auto r = submit(c, "bring water to the person");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  json q = body_of(r);
  EXPECT_EQ(q["queued"], true);
  EXPECT_EQ(q["position"], 1);
  const int id = q["request"];
  EXPECT_GT(id, body_of(first)["request"].get<int>());
  json list = body_of(c.Get("/api/queue"));
  ASSERT_EQ(list["requests"].size(), 1u) << list.dump();
  EXPECT_EQ(list["requests"][0]["id"], id);
  EXPECT_EQ(list["requests"][0]["goal"], "bring water to the person");
  EXPECT_EQ(list["held"], false);
  EXPECT_EQ(list["capacity"], 8);
  // The status carries it too (the page's list).
  EXPECT_EQ(body_of(c.Get("/api/status"))["queue"]["requests"].size(), 1u);
  // When the first has ended, the queued one runs, as a mission of its own.
  json st = wait_status(c, [&](const json& s) { return s["request"] == id && s["phase"] == "finished"; });
  EXPECT_EQ(st["goal"], "bring water to the person");
  EXPECT_EQ(st["report"]["outcome"], "goal_reached") << st.dump();
  EXPECT_EQ(s.mission.runs(), 2);
  EXPECT_TRUE(body_of(c.Get("/api/queue"))["requests"].empty());
}

TEST(ServerQueue, AFullQueueIs429WithTheReason) {
  Running s(2, queue_of(2));
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  EXPECT_EQ(submit(c, "bring water to the person")->status, 202);
  EXPECT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  auto r = submit(c, "bring water to the person");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 429);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("the queue is full: 2 requests wait already"), std::string::npos)
      << r->body;
  c.Post("/api/stop", "", "application/json");
}

TEST(ServerQueue, WithoutAQueueASecondGoalIs409AsBefore) {
  Running s(2, queue_of(0));
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  auto r = submit(c, "bring water to the person");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("a mission is running"), std::string::npos);
  c.Post("/api/stop", "", "application/json");
}

TEST(ServerQueue, CancellingAQueuedOneAnUnknownOneAndTheRunningOne) {
  Running s(2);
  auto c = s.client();
  auto first = submit(c, "bring migralgine to the person");
  const int running = body_of(first)["request"];
  const int queued = body_of(submit(c, "bring water to the person"))["request"];
  auto unknown = c.Delete("/api/queue/99999");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_NE(body_of(unknown)["error"].get<std::string>().find("no request 99999 waits"), std::string::npos);
  for (const char* bad : {"/api/queue/abc", "/api/queue/-1", "/api/queue/1e3", "/api/queue/99999999999999999999"}) {
    auto r = c.Delete(bad);
    ASSERT_TRUE(r) << bad;
    EXPECT_EQ(r->status, 400) << bad << " " << r->body;
  }
  auto busy = c.Delete("/api/queue/" + std::to_string(running));
  ASSERT_TRUE(busy);
  EXPECT_EQ(busy->status, 409);
  EXPECT_NE(body_of(busy)["error"].get<std::string>().find("is running"), std::string::npos) << busy->body;
  auto ok = c.Delete("/api/queue/" + std::to_string(queued));
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_EQ(body_of(ok)["cancelled"], queued);
  EXPECT_TRUE(body_of(c.Get("/api/queue"))["requests"].empty());
  EXPECT_EQ(c.Delete("/api/queue/" + std::to_string(queued))->status, 404) << "cancelled twice";
  EXPECT_EQ(c.Delete("/api/missions")->status, 405) << "DELETE is for the queue only";
  c.Post("/api/stop", "", "application/json");
  wait_status(c, [](const json& s) { return s["phase"] == "finished"; });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(s.mission.runs(), 1) << "the cancelled request never ran";
}

TEST(ServerQueue, AnotherSitesPageCannotCancelOrResume) {
  Running s(2);
  auto c = s.client();
  submit(c, "bring migralgine to the person");
  const int queued = body_of(submit(c, "bring water to the person"))["request"];
  httplib::Headers evil = {{"Origin", "http://evil.example"}};
  auto r = c.Delete("/api/queue/" + std::to_string(queued), evil);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  auto resume = c.Post("/api/queue/resume", evil, "", "application/json");
  ASSERT_TRUE(resume);
  EXPECT_EQ(resume->status, 403);
  EXPECT_EQ(body_of(c.Get("/api/queue"))["requests"].size(), 1u);
  c.Post("/api/stop", "", "application/json");
}

// The stop while requests wait: the mission stops at once, the queue is held (nothing starts by
// itself), and the person goes on with POST /api/queue/resume.
TEST(ServerQueue, AStopHoldsTheQueueUntilThePersonGoesOn) {
  Running s(5);
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  const int queued = body_of(submit(c, "bring water to the person"))["request"];
  const auto t0 = std::chrono::steady_clock::now();
  json stop = body_of(c.Post("/api/stop", "", "application/json"));
  EXPECT_EQ(stop["stopped"], true);
  json st = wait_status(c, [](const json& s) { return s["phase"] == "finished"; });
  EXPECT_EQ(st["report"]["outcome"], "stopped");
  (void)t0;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(s.mission.runs(), 1) << "an emergency stop does not start the next request";
  json q = body_of(c.Get("/api/queue"));
  EXPECT_EQ(q["held"], true);
  ASSERT_EQ(q["requests"].size(), 1u);
  auto go = c.Post("/api/queue/resume", "", "application/json");
  ASSERT_EQ(go->status, 200) << go->body;
  EXPECT_EQ(body_of(go)["started"], queued);
  wait_status(c, [&](const json& s) { return s["request"] == queued; });
  // The page's mission begins before the run does: wait for the run itself, bounded.
  for (int i = 0; i < 500 && s.mission.runs() < 2; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(s.mission.runs(), 2);
  c.Post("/api/stop", "", "application/json");
}

// Twenty goals at once while busy, against a bound of 8: exactly 8 queued, each with its own id,
// the others refused with 429; none lost, none twice.
TEST(ServerQueue, ManyRequestsAtOnce) {
  Running s(2, queue_of(8));
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  std::vector<int> statuses(20, 0), ids(20, 0);
  std::vector<std::thread> threads;
  for (int i = 0; i < 20; ++i)
    threads.emplace_back([&, i] {
      auto cl = s.client();
      auto r = submit(cl, "bring water to the person");
      if (!r) return;
      statuses[i] = r->status;
      if (r->status == 202) ids[i] = json::parse(r->body)["request"];
    });
  for (auto& t : threads) t.join();
  int queued = 0, full = 0;
  std::set<int> unique;
  for (int i = 0; i < 20; ++i) {
    if (statuses[i] == 202) ++queued, unique.insert(ids[i]);
    if (statuses[i] == 429) ++full;
  }
  EXPECT_EQ(queued, 8);
  EXPECT_EQ(full, 12);
  EXPECT_EQ(unique.size(), 8u);
  EXPECT_EQ(body_of(c.Get("/api/queue"))["requests"].size(), 8u);
  c.Post("/api/stop", "", "application/json");
}

// The real mission on examples/sam: a request queued while the robot sets off for the kitchen
// table is taken on the same trip (cheaper, as the planner proves), said so on the page; an
// unknown thing is refused at once (422), not when its turn comes.
TEST(ServerQueueWithRealMission, AMergeIsToldAndABadRequestIsRefusedAtOnce) {
  midas::supervisor::MissionOptions options;
  options.robot = midas::robot::simulated_robot();
  options.realtime = true;
  options.time_scale = 20;
  options.queue = std::make_shared<midas::supervisor::RequestQueue>(4);
  auto mission = midas::server::make_mission_backend(MIDAS_SOURCE_DIR "/examples/sam", options);
  ServerOptions o;
  o.port = 0;
  Server server(*mission, o);
  const int port = server.start();
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  auto bad = submit(c, "bring unicorn to the person");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422) << bad->body;
  auto r = submit(c, "put the glass on the kitchen table");
  ASSERT_EQ(r->status, 202) << r->body;
  json q = body_of(r);
  EXPECT_EQ(q["queued"], true);
  EXPECT_EQ(q["said"], "Put the glass of water on the kitchen table");
  json st = wait_status(c, [](const json& s) { return !s["merged"].empty(); });
  ASSERT_EQ(st["merged"].size(), 1u) << st.dump();
  EXPECT_NE(st["merged"][0]["why"].get<std::string>().find("instead of"), std::string::npos);
  EXPECT_TRUE(body_of(c.Get("/api/queue"))["requests"].empty());
  st = wait_status(c, [](const json& s) { return s["phase"] == "finished"; });
  EXPECT_EQ(st["report"]["outcome"], "goal_reached") << st.dump();
  EXPECT_NE(st["told"].get<std::string>().find("on the same trip"), std::string::npos) << st["told"];
  c.Post("/api/stop", "", "application/json");
}

}  // namespace
