// The live view over a WebSocket (/api/live): the mission as it happens, the stop sent on the
// socket, another site's page refused, as many views as tabs without holding up the stop.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mission_double.hpp"
#include "server/server.hpp"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using nlohmann::json;
using midas::server::Server;
using midas::server::ServerOptions;
using midas::server::doubles::MissionDouble;

struct Running {
  explicit Running(double speed, ServerOptions options = {}) : mission(speed) {
    options.host = "127.0.0.1";
    options.port = 0;
    server = std::make_unique<Server>(mission, options);
    port = server->start();
  }
  MissionDouble mission;
  std::unique_ptr<Server> server;
  int port = 0;
};

// One HTTP exchange on a connection of its own.
http::response<http::string_body> exchange(int port, http::verb verb, const std::string& target,
                                           const std::string& body = "") {
  asio::io_context ioc;
  beast::tcp_stream stream(ioc);
  stream.expires_after(std::chrono::seconds(20));
  stream.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
  http::request<http::string_body> req{verb, target, 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
  if (!body.empty()) {
    req.set(http::field::content_type, "application/json");
    req.body() = body;
  }
  req.prepare_payload();
  http::write(stream, req);
  beast::flat_buffer buf;
  http::response<http::string_body> res;
  http::read(stream, buf, res);
  return res;
}

class Live {
 public:
  Live(int port, const std::string& target, const std::string& origin = "")
      : ws_(ioc_) {
    auto& s = beast::get_lowest_layer(ws_);
    s.expires_after(std::chrono::seconds(20));
    s.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    ws_.set_option(websocket::stream_base::decorator([origin](websocket::request_type& r) {
      if (!origin.empty()) r.set(http::field::origin, origin);
    }));
    ws_.handshake(response_, "127.0.0.1:" + std::to_string(port), target);
  }
  json read() {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(20));
    beast::flat_buffer buf;
    ws_.read(buf);
    return json::parse(beast::buffers_to_string(buf.data()));
  }
  // The next message of that type, skipping others (the world, ticks).
  json next(const std::string& type) {
    for (;;) {
      json m = read();
      if (m["type"] == type) return m;
    }
  }
  void send(const json& m) { ws_.write(asio::buffer(m.dump())); }

 private:
  asio::io_context ioc_;
  websocket::stream<beast::tcp_stream> ws_;
  websocket::response_type response_;
};

const std::string kGoal = R"({"goal": "bring migralgine to the person"})";

TEST(LiveView, TheMissionArrivesInOrderOnTheSocket) {
  Running s(2000);
  Live view(s.port, "/api/live?after=0");
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  std::vector<std::string> types;
  std::uint64_t last_id = 0;
  bool world = false;
  for (;;) {
    json m = view.read();
    if (m["type"] == "world") {
      world = true;
      EXPECT_TRUE(m["data"]["robot"].is_object());
      continue;
    }
    if (m["type"] == "tick") continue;
    ASSERT_TRUE(m["id"].is_number()) << m.dump();
    EXPECT_GT(m["id"].get<std::uint64_t>(), last_id);
    last_id = m["id"];
    types.push_back(m["type"]);
    if (m["type"] == "finished") {
      EXPECT_EQ(m["data"]["report"]["outcome"], "goal_reached");
      break;
    }
  }
  ASSERT_GE(types.size(), 4u);
  EXPECT_EQ(types[0], "mission");
  EXPECT_EQ(types[1], "plan");
  EXPECT_NE(std::find(types.begin() + 2, types.end(), "state"), types.end());
  EXPECT_TRUE(world);
}

TEST(LiveView, AViewOpenedLateGetsWhatHappenedAfterItsEvent) {
  Running s(2000);
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  json status;
  for (int i = 0; i < 3000; ++i) {
    status = json::parse(exchange(s.port, http::verb::get, "/api/status").body());
    if (status["phase"] == "finished") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(status["phase"], "finished");
  Live from_start(s.port, "/api/live?after=0");
  EXPECT_EQ(from_start.next("mission")["id"], 1);
  EXPECT_EQ(from_start.next("finished")["id"], status["event_id"]);
  // From the last event: nothing of the past; the next mission's first event comes first.
  Live from_now(s.port, "/api/live?after=" + std::to_string(status["event_id"].get<std::uint64_t>()));
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  json m = from_now.next("mission");
  EXPECT_EQ(m["id"], status["event_id"].get<std::uint64_t>() + 1);
}

TEST(LiveView, TheStopSentOnTheSocketStopsTheRobot) {
  Running s(5);
  Live view(s.port, "/api/live");
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  view.send({{"type", "stop"}});
  json answer = view.next("stopped");
  EXPECT_EQ(answer["data"]["stopped"], true);
  EXPECT_EQ(view.next("finished")["data"]["report"]["outcome"], "stopped");
  // Anything else on the socket is ignored.
  view.send({{"type", "goal"}, {"goal", "bring water to the person"}});
  view.send("not json");
  EXPECT_EQ(json::parse(exchange(s.port, http::verb::get, "/api/status").body())["mission"], 1);
}

TEST(LiveView, AnotherSitesPageCannotOpenIt) {
  Running s(5);
  try {
    Live view(s.port, "/api/live", "http://evil.example");
    FAIL() << "a socket from another site's page was accepted";
  } catch (const boost::system::system_error& e) {
    EXPECT_EQ(e.code(), websocket::error::upgrade_declined) << e.what();
  }
  Live own(s.port, "/api/live", "http://127.0.0.1:" + std::to_string(s.port));
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  EXPECT_EQ(own.next("mission")["data"]["mission"], 1);
  exchange(s.port, http::verb::post, "/api/stop");
}

TEST(LiveView, ManyViewsOpenTheStopStillStops) {
  ServerOptions o;
  o.max_views = 40;
  Running s(5, o);
  std::vector<std::unique_ptr<Live>> views;
  for (int i = 0; i < 40; ++i) views.push_back(std::make_unique<Live>(s.port, "/api/live"));
  // One more is refused: views are bounded, the stop is not.
  try {
    Live extra(s.port, "/api/live");
    FAIL() << "a view beyond max_views was accepted";
  } catch (const boost::system::system_error& e) {
    EXPECT_EQ(e.code(), websocket::error::upgrade_declined);
  }
  ASSERT_EQ(exchange(s.port, http::verb::post, "/api/missions", kGoal).result_int(), 202);
  auto stop = exchange(s.port, http::verb::post, "/api/stop");
  ASSERT_EQ(stop.result_int(), 200);
  EXPECT_EQ(json::parse(stop.body())["stopped"], true);
  // Every view sees the end.
  for (auto& v : views) EXPECT_EQ(v->next("finished")["data"]["report"]["outcome"], "stopped");
}

TEST(LiveView, TheRouteWantsAnUpgrade) {
  Running s(5);
  EXPECT_EQ(exchange(s.port, http::verb::get, "/api/live").result_int(), 426);
  EXPECT_EQ(exchange(s.port, http::verb::get, "/api/live?after=x").result_int(), 400);
}

}  // namespace
