// The API over real HTTP on an ephemeral loopback port, with the mission double behind it.
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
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
using midas::server::doubles::MissionDouble;

using midas::server::testing::body_of;
using midas::server::testing::Running;
using midas::server::testing::submit;

httplib::Result submit_from(httplib::Client& c, const std::string& goal, const httplib::Headers& headers) {
  return c.Post("/api/missions", headers, json{{"goal", goal}}.dump(), "application/json");
}

// Polls the status until the mission has finished; bounded, so that a hang fails the test.
json wait_finished(httplib::Client& c) {
  for (int i = 0; i < 6000; ++i) {
    auto r = c.Get("/api/status");
    if (r && r->status == 200) {
      json s = body_of(r);
      if (s["phase"] == "finished") return s;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the mission did not finish";
  return {};
}

TEST(ServerApi, GoalsOfTheWorldWithItemsByNameAndIcon) {
  Running s(1000);
  auto c = s.client();
  auto r = c.Get("/api/goals");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
  json g = body_of(r);
  bool found = false;
  int puts = 0;  // the double offers "put ITEM in SCENE" for every scene but the item's own
  const std::string put = "put migralgine in ";
  for (const auto& goal : g["goals"]) {
    const std::string request = goal["request"].get<std::string>();
    if (request == "bring migralgine to the person") {
      found = true;
      EXPECT_EQ(goal["item"], "migralgine");
      EXPECT_EQ(goal["place_kind"], "person");
      EXPECT_EQ(goal["label"], "Bring it to me");
    }
    if (request.rfind(put, 0) == 0) {
      ++puts;
      EXPECT_EQ(goal["place_kind"], "scene") << request;
      EXPECT_EQ(goal["label"], "Put it in the " + request.substr(put.size())) << request;
    }
  }
  EXPECT_TRUE(found);
  EXPECT_GT(puts, 0);
  ASSERT_EQ(g["items"].size(), 2u);
  EXPECT_EQ(g["items"][0]["label"], "migraine tablets");
  EXPECT_FALSE(g["items"][0]["icon"].get<std::string>().empty());
}

TEST(ServerApi, AGoalNamingUnknownThingsIs422WithTheReason) {
  Running s(1000);
  auto c = s.client();
  auto r = submit(c, "bring unicorn to the person");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422);
  json e = body_of(r);
  EXPECT_NE(e["error"].get<std::string>().find("unicorn"), std::string::npos) << e.dump();
  EXPECT_EQ(e["diagnostics"][0]["file"], "goal");
  // The page shows it from the status too.
  json st = body_of(c.Get("/api/status"));
  EXPECT_EQ(st["phase"], "finished");
  EXPECT_NE(st["error"]["reason"].get<std::string>().find("unicorn"), std::string::npos);
}

TEST(ServerApi, MalformedOrMisshapenBodiesAre4xx) {
  Running s(1000);
  auto c = s.client();
  auto r = c.Post("/api/missions", "{\"goal\": ", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("not valid JSON"), std::string::npos);
  r = c.Post("/api/missions", "[1, 2]", "application/json");
  EXPECT_EQ(r->status, 400);
  r = c.Post("/api/missions", R"({"goal": 3})", "application/json");
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("field goal"), std::string::npos);
  r = c.Post("/api/missions", R"({"goal": "   "})", "application/json");
  EXPECT_EQ(r->status, 422);
  // A form post from another page cannot start the robot.
  r = c.Post("/api/missions", "goal=bring+migralgine+to+the+person", "application/x-www-form-urlencoded");
  EXPECT_EQ(r->status, 415);
  EXPECT_EQ(s.mission.runs(), 0);
}

TEST(ServerApi, ABodyTooLargeIs413) {
  ServerOptions o;
  o.max_body_bytes = 1024;
  Running s(1000, o);
  auto c = s.client();
  std::string big = json{{"goal", std::string(4096, 'x')}}.dump();
  auto r = c.Post("/api/missions", big, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(s.mission.runs(), 0);
}

TEST(ServerApi, ATokenIsRequiredWhenSet) {
  ServerOptions o;
  o.token = "s3cret";
  Running s(1000, o);
  auto c = s.client();
  auto r = c.Get("/api/status");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  r = c.Get("/");
  EXPECT_EQ(r->status, 401);
  r = c.Get("/api/status", {{"Authorization", "Bearer wrong"}});
  EXPECT_EQ(r->status, 401);
  r = c.Get("/api/status", {{"Authorization", "Bearer s3cret"}});
  EXPECT_EQ(r->status, 200);
  // The page is opened with ?token=; its own requests then carry the cookie.
  r = c.Get("/?token=s3cret");
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->get_header_value("Set-Cookie").find("midas_token=s3cret"), std::string::npos);
  EXPECT_NE(r->get_header_value("Set-Cookie").find("HttpOnly"), std::string::npos);
  r = c.Get("/app.js", {{"Cookie", "a=b; midas_token=s3cret"}});
  EXPECT_EQ(r->status, 200);
  r = c.Post("/api/stop", "", "application/json");
  EXPECT_EQ(r->status, 401);
}

TEST(ServerApi, OffLoopbackATokenIsMadeUp) {
  MissionDouble mission(1000);
  ServerOptions o;
  o.host = "0.0.0.0";  // not bound: the token is decided at construction
  Server server(mission, o);
  EXPECT_EQ(server.token().size(), 32u);
  Server other(mission, o);
  EXPECT_NE(server.token(), other.token());
  ServerOptions local;
  Server loopback(mission, local);
  EXPECT_TRUE(loopback.token().empty());
  EXPECT_TRUE(midas::server::is_loopback("127.0.0.1"));
  EXPECT_TRUE(midas::server::is_loopback("::1"));
  EXPECT_FALSE(midas::server::is_loopback("192.168.1.2"));
}

TEST(ServerApi, WithoutTokenOnlyTheExactLoopbackNamesWithThePortAreServed) {
  Running s(1000);
  auto c = s.client();
  const std::string port = ":" + std::to_string(s.port);
  // DNS rebinding: a site's name pointed at 127.0.0.1 reaches the server with its own Host.
  for (const std::string& host : std::vector<std::string>{"evil.example" + port, "127.evil.example" + port,
                                                          "127.evil.example", "127.0.0.1.evil.example" + port,
                                                          "localhost", "localhost:1", ""}) {
    auto r = c.Get("/api/status", {{"Host", host}});
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->status, 403) << host;
    r = submit_from(c, "bring migralgine to the person", {{"Host", host}});
    EXPECT_EQ(r->status, 403) << host;
  }
  EXPECT_EQ(s.mission.runs(), 0);
  for (const std::string& host : std::vector<std::string>{"localhost" + port, "127.0.0.1" + port, "[::1]" + port}) {
    auto r = c.Get("/api/status", {{"Host", host}});
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->status, 200) << host;
  }
}

TEST(ServerApi, AStateChangeFromAnotherSitesPageIsRefused) {
  Running s(5);
  auto c = s.client();
  const std::string own = "http://127.0.0.1:" + std::to_string(s.port);
  for (const std::string& origin :
       std::vector<std::string>{"http://evil.example", "null", "http://localhost:" + std::to_string(s.port)}) {
    auto r = submit_from(c, "bring migralgine to the person", {{"Origin", origin}});
    ASSERT_TRUE(r) << origin;
    EXPECT_EQ(r->status, 403) << origin;
    EXPECT_NE(body_of(r)["error"].get<std::string>().find("another site"), std::string::npos);
    r = c.Post("/api/stop", {{"Origin", origin}}, "", "application/json");
    EXPECT_EQ(r->status, 403) << origin;
  }
  EXPECT_EQ(s.mission.runs(), 0);
  // Reading is not a change: a foreign page cannot read the answer anyway (no CORS headers).
  EXPECT_EQ(c.Get("/api/status", {{"Origin", "http://evil.example"}})->status, 200);
  // The page's own origin starts a mission and stops it; so does a request from no page.
  auto r = submit_from(c, "bring migralgine to the person", {{"Origin", own}});
  ASSERT_EQ(r->status, 202) << r->body;
  r = c.Post("/api/stop", {{"Origin", own}}, "", "application/json");
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(body_of(r)["stopped"], true);
  wait_finished(c);
  EXPECT_EQ(c.Post("/api/stop", "", "application/json")->status, 200);
}

TEST(ServerApi, WithATokenAnyHostButStillOnlyTheOwnOrigin) {
  ServerOptions o;
  o.token = "s3cret";
  Running s(1000, o);
  auto c = s.client();
  c.set_bearer_token_auth("s3cret");
  EXPECT_EQ(c.Get("/api/status", {{"Host", "robot.home:8080"}})->status, 200);
  auto r = c.Post("/api/stop", {{"Host", "robot.home:8080"}, {"Origin", "http://evil.example"}}, "", "application/json");
  EXPECT_EQ(r->status, 403);
  r = c.Post("/api/stop", {{"Host", "robot.home:8080"}, {"Origin", "https://robot.home:8080"}}, "", "application/json");
  EXPECT_EQ(r->status, 200);
}

// Two servers on one port would split the requests, stops included, between them at random.
TEST(ServerApi, ASecondServerOnTheSamePortFailsWithTheReason) {
  Running first(1000);
  MissionDouble mission(1000);
  ServerOptions o;
  o.port = first.port;
  Server second(mission, o);
  try {
    second.bind();
    FAIL() << "a second server listens on port " << first.port;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port)), std::string::npos) << e.what();
  }
  auto c = first.client();
  EXPECT_EQ(c.Get("/api/status")->status, 200);
}

TEST(ServerApi, OnlyTheEmbeddedFilesAreServed) {
  Running s(1000);
  auto c = s.client();
  auto r = c.Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(r->body.find("<html"), std::string::npos);
  EXPECT_FALSE(r->get_header_value("Content-Security-Policy").empty());
  r = c.Get("/app.js");
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  r = c.Get("/style.css");
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/css; charset=utf-8");
  for (const char* path : {"/../../../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fCMakeLists.txt",
                           "/web/index.html", "/CMakeLists.txt", "//etc/passwd", "/index.html/..", "/nothing.js"}) {
    r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
    EXPECT_EQ(r->body.find("root:"), std::string::npos) << path;
  }
  r = c.Get("/api/nothing");
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(body_of(r)["error"], "no such API route");
}

TEST(ServerApi, NoPlanBeforeAMission) {
  Running s(1000);
  auto c = s.client();
  EXPECT_EQ(c.Get("/api/plan")->status, 404);
  EXPECT_EQ(c.Get("/api/scenario")->status, 404);
  json st = body_of(c.Get("/api/status"));
  EXPECT_EQ(st["phase"], "idle");
  json stop = body_of(c.Post("/api/stop", "", "application/json"));
  EXPECT_EQ(stop["stopped"], false);
}

TEST(ServerApi, AMissionRunsToTheGoalAndEveryViewFollows) {
  Running s(2000);
  auto c = s.client();
  auto r = submit(c, "bring migralgine to the person");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  EXPECT_EQ(body_of(r)["goal_pddl"], "(position migralgine pt5)");
  json st = wait_finished(c);
  EXPECT_EQ(st["report"]["outcome"], "goal_reached");
  EXPECT_EQ(st["state"], "PlanCompleted");

  json plan = body_of(c.Get("/api/plan"));
  ASSERT_EQ(plan["steps"].size(), 14u);
  EXPECT_EQ(plan["steps"][1]["state"], "move-mobile-base pt1 pt2 ptrt rotrt abm");
  // The route on the map: from pt1 to pt5, through the doorway in the wall at x = 5 m.
  const json& route = plan["route"];
  ASSERT_GE(route.size(), 5u);
  EXPECT_EQ(route.front(), json::array({1.0, 1.0}));
  EXPECT_EQ(route.back(), json::array({8.5, 1.5}));
  int crossings = 0;
  for (std::size_t k = 1; k < route.size(); ++k) {
    const double ax = route[k - 1][0], ay = route[k - 1][1], bx = route[k][0], by = route[k][1];
    if ((ax - 5) * (bx - 5) >= 0) continue;
    const double y = ay + (by - ay) * (5 - ax) / (bx - ax);
    ++crossings;
    EXPECT_TRUE(y > 2.5 && y < 3.5) << "crosses the wall at y = " << y << " in " << route.dump();
  }
  EXPECT_EQ(crossings, 1) << route.dump();

  // Every step's state was entered, in order, then the final one; a later stage of a step is a
  // state of its own, named after the step's with " [NAME]" (here the arm's, after the base's approach).
  ASSERT_EQ(st["states_entered"].size(), 16u);
  std::vector<std::string> steps, stages;
  for (const json& e : st["states_entered"]) {
    std::string s = e["state"];
    (s.back() == ']' ? stages : steps).push_back(s);
  }
  ASSERT_EQ(steps.size(), 15u);
  for (std::size_t k = 0; k < 14; ++k) EXPECT_EQ(steps[k], plan["steps"][k]["state"]);
  EXPECT_EQ(steps[14], "PlanCompleted");
  EXPECT_EQ(stages, std::vector<std::string>{"arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]"});

  json sc = body_of(c.Get("/api/scenario"));
  const json& seq = sc["sequences"][0];
  EXPECT_EQ(seq["states"][0]["kind"], "initial");
  EXPECT_TRUE(seq["all_states"].is_object());
  EXPECT_EQ(seq["all_states"]["transitions"][0]["event"], "User_EmergencyStop");
  for (const auto& state : seq["states"]) EXPECT_NE(state["name"], "AllStates");

  json w = body_of(c.Get("/api/world"));
  EXPECT_EQ(w["live"]["robot"]["waypoint"], "pt5");
  EXPECT_EQ(w["map"]["rows"].size(), 60u);
  EXPECT_EQ(w["map"]["rows"][0].get<std::string>().size(), 100u);
  bool dropped = false;
  for (const auto& i : w["live"]["items"]) dropped |= i["name"] == "migralgine" && i["waypoint"] == "pt5";
  EXPECT_TRUE(dropped) << w["live"].dump();

  json trace = body_of(c.Get("/api/trace"));
  ASSERT_GT(trace["lines"].size(), 15u);
  EXPECT_EQ(trace["lines"].back()["kind"], "finished");
}

TEST(ServerApi, ASecondMissionWhileOneRunsIs409WithoutAQueueAndTheStopEndsTheFirst) {
  ServerOptions no_queue;
  no_queue.queue_capacity = 0;  // queued otherwise: tests/server/queue_test.cpp
  Running s(5, no_queue);  // slow enough to be still running
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  auto r = submit(c, "bring water to the person");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  EXPECT_NE(body_of(r)["error"].get<std::string>().find("a mission is running"), std::string::npos);
  json stop = body_of(c.Post("/api/stop", "", "application/json"));
  EXPECT_EQ(stop["stopped"], true);
  json st = wait_finished(c);
  EXPECT_EQ(st["report"]["outcome"], "stopped");
  EXPECT_EQ(st["state"], "PlanFailed");
  EXPECT_EQ(s.mission.runs(), 1);
  // Once it has ended, the next is taken.
  s.mission.emergency_stop();
  r = submit(c, "bring water to the person");
  EXPECT_EQ(r->status, 202);
  c.Post("/api/stop", "", "application/json");
  wait_finished(c);
  EXPECT_EQ(s.mission.runs(), 2);
}

TEST(ServerApi, TheEventStreamCarriesTheMissionAsItHappens) {
  Running s(2000);
  auto events = s.client();
  std::string stream;
  std::thread reader([&] {
    events.Get("/api/events?after=0", [&](const char* data, std::size_t n) {
      stream.append(data, n);
      // Read on until the finished event's data is whole: it may come in more than one chunk.
      auto finished = stream.find("event: finished");
      return finished == std::string::npos || stream.find("\n\n", finished) == std::string::npos;
    });
  });
  // The stream is open once the reader waits; submitting before it opens is fine too (after=0).
  auto c = s.client();
  ASSERT_EQ(submit(c, "bring migralgine to the person")->status, 202);
  reader.join();
  auto at = [&](const std::string& what) { return stream.find(what); };
  ASSERT_NE(at("event: mission"), std::string::npos) << stream.substr(0, 500);
  ASSERT_NE(at("event: plan"), std::string::npos);
  ASSERT_NE(at("event: state"), std::string::npos);
  ASSERT_NE(at("event: world"), std::string::npos);
  EXPECT_LT(at("event: mission"), at("event: plan"));
  EXPECT_LT(at("event: plan"), at("event: state"));
  EXPECT_LT(at("event: state"), at("event: finished"));
  EXPECT_NE(at("\"outcome\":\"goal_reached\""), std::string::npos);
}

}  // namespace

namespace {

// The real mission on examples/sam behind the same server, fast.
TEST(ServerWithRealMission, BringsMigralgineToThePerson) {
  midas::supervisor::MissionOptions options;
  options.robot = midas::robot::simulated_robot();
  options.realtime = true;
  options.time_scale = 1000;
  auto mission = midas::server::make_mission_backend(MIDAS_SOURCE_DIR "/examples/sam", options);
  ServerOptions o;
  o.port = 0;
  Server server(*mission, o);
  const int port = server.start();
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  json goals = body_of(c.Get("/api/goals"));
  bool offered = false;
  // Labelled and confirmed in the package's words (examples/sam/requests.yaml, words.yaml).
  for (const auto& g : goals["goals"])
    offered |= g["request"] == "bring migralgine to the person" &&
               g["label"] == "Bring it to me (to where I sit, put down beside me)" &&
               g["confirm"] == "Bring the migraine tablets to me, to put down beside me";
  EXPECT_TRUE(offered) << goals.dump();

  auto bad = submit(c, "bring unicorn to the person");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
  // Said to the person: no field name before it (the diagnostics carry it).
  EXPECT_EQ(body_of(bad)["error"].get<std::string>().rfind("I do not know 'unicorn'. I know ", 0), 0u) << bad->body;
  EXPECT_EQ(body_of(bad)["diagnostics"][0]["file"], "goal");

  auto r = submit(c, "bring migralgine to the person");
  ASSERT_EQ(r->status, 202) << r->body;
  json st = wait_finished(c);
  EXPECT_EQ(st["report"]["outcome"], "goal_reached") << st.dump();
  EXPECT_EQ(st["state"], "PlanCompleted");
  json w = body_of(c.Get("/api/world"));
  EXPECT_EQ(w["live"]["robot"]["waypoint"], "pt5");
  json plan = body_of(c.Get("/api/plan"));
  EXPECT_EQ(plan["goal_pddl"], "(position migralgine pt5)");
  EXPECT_GT(plan["route"].size(), 4u);
  // Each step in the package's words (examples/sam/words.yaml), for the person and for the
  // engineer; the state events carry the person's, and the page's "doing" line is it.
  ASSERT_GT(plan["steps"].size(), 1u);
  EXPECT_EQ(plan["steps"][1]["action"], "move-mobile-base");
  EXPECT_EQ(plan["steps"][1]["person"], "I am going to the kitchen table");
  EXPECT_EQ(plan["steps"][1]["engineer"], "drive from pt1 to pt2, arm in ptrt rotrt");
  ASSERT_GT(st["states_entered"].size(), 1u);
  EXPECT_EQ(st["states_entered"][1]["says"], "I am going to the kitchen table");
  json plans = body_of(c.Get("/api/plans"));
  ASSERT_EQ(plans["plans"].size(), 1u);
  EXPECT_EQ(plans["plans"][0]["attempt"], 0);
}

// A replan is told to the person with its reason (issue 15.6, 19.4): not the failed plan's last
// words; the plan left behind stays in the history with why.
TEST(ServerWithRealMission, AReplanIsToldAndKept) {
  midas::supervisor::MissionOptions options;
  options.robot = midas::robot::simulated_robot();
  options.realtime = true;
  options.time_scale = 1000;
  options.faults = {"door-closed=kitchen-door"};
  auto mission = midas::server::make_mission_backend(MIDAS_SOURCE_DIR "/examples/sam", options);
  ServerOptions o;
  o.port = 0;
  Server server(*mission, o);
  const int port = server.start();
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  auto r = submit(c, "bring migralgine to the person");
  ASSERT_EQ(r->status, 202) << r->body;
  json st = wait_finished(c);
  EXPECT_EQ(st["report"]["outcome"], "goal_reached") << st.dump();
  json plans = body_of(c.Get("/api/plans"));
  ASSERT_EQ(plans["plans"].size(), 2u) << plans.dump();
  EXPECT_EQ(plans["plans"][1]["attempt"], 1);
  EXPECT_EQ(plans["plans"][1]["reason"], "the kitchen-door is closed");
  const std::string told = plans["plans"][1]["told"];
  EXPECT_EQ(told.rfind("The kitchen door is closed; I am ", 0), 0u) << told;
  EXPECT_GT(plans["plans"][0]["plan"]["steps"].size(), 0u);
  // The failed plan's message is followed at once by the reason.
  std::vector<std::string> said;
  for (const auto& m : st["messages"])
    if (m["text"].get<std::string>().rfind("agent ", 0) != 0) said.push_back(m["text"]);
  auto failed = std::find(said.begin(), said.end(), "I have stopped: this plan did not work");
  ASSERT_NE(failed, said.end()) << st["messages"].dump();
  ASSERT_NE(failed + 1, said.end());
  EXPECT_EQ(*(failed + 1), told);
  EXPECT_EQ(said.back(), "Task done");
}

}  // namespace
