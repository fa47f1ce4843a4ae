// The server under attack and faults, over raw sockets: the stop with no body, a stop whose body
// never comes, idle and trickling connections by the hundred.
// Each case asserts what the person relies on: the stop is answered and the robot stops.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mission_double.hpp"
#include "server/server.hpp"

namespace {

using nlohmann::json;
using midas::server::Server;
using midas::server::ServerOptions;
using midas::server::doubles::MissionDouble;

// A TCP connection to the server; a receive timeout bounds every read, so that a server that
// never answers fails the test instead of hanging it.
class Socket {
 public:
  explicit Socket(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
    if (fd_ < 0) throw std::runtime_error("socket");
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      throw std::runtime_error("connect");
    }
    timeval t{20, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &t, sizeof t);
  }
  ~Socket() { ::close(fd_); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  void send(const std::string& bytes) { ASSERT_EQ(::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size())); }
  // Reads one answer: the header, then Content-Length bytes of body. Empty when none came.
  std::string answer() {
    std::string in;
    char buf[4096];
    for (;;) {
      const auto end = in.find("\r\n\r\n");
      if (end != std::string::npos) {
        const auto cl = in.find("Content-Length: ");
        const std::size_t length = cl == std::string::npos || cl > end ? 0 : std::stoul(in.substr(cl + 16));
        if (in.size() >= end + 4 + length) return in.substr(0, end + 4 + length);
      }
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return in;
      in.append(buf, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
};

int status_of(const std::string& answer) { return answer.size() > 12 ? std::stoi(answer.substr(9, 3)) : 0; }
json body_of(const std::string& answer) { return json::parse(answer.substr(answer.find("\r\n\r\n") + 4)); }

std::string request(const std::string& method, const std::string& path, int port, const std::string& extra = "",
                    const std::string& body = "") {
  return method + " " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n" + extra + "\r\n" + body;
}

json status(int port) {
  Socket s(port);
  s.send(request("GET", "/api/status", port));
  return body_of(s.answer());
}

json wait_finished(int port) {
  for (int i = 0; i < 3000; ++i) {
    json st = status(port);
    if (st["phase"] == "finished") return st;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ADD_FAILURE() << "the mission did not finish";
  return {};
}

struct Running {
  explicit Running(ServerOptions options = {}) : mission(5) {
    options.host = "127.0.0.1";
    options.port = 0;
    server = std::make_unique<Server>(mission, options);
    port = server->start();
  }
  // A goal, started and past its planning.
  void start_mission() {
    Socket s(port);
    const std::string body = R"({"goal": "bring migralgine to the person"})";
    s.send(request("POST", "/api/missions", port,
                   "Content-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n", body));
    ASSERT_EQ(status_of(s.answer()), 202);
  }
  MissionDouble mission;
  std::unique_ptr<Server> server;
  int port = 0;
};

// curl -X POST http://127.0.0.1:8080/api/stop: no body, no Content-Length.
TEST(ServerUnderAttack, TheStopWithNoBodyAndNoLengthStops) {
  Running s;
  s.start_mission();
  Socket c(s.port);
  c.send(request("POST", "/api/stop", s.port));
  const std::string a = c.answer();
  ASSERT_EQ(status_of(a), 200) << a;
  EXPECT_EQ(body_of(a)["stopped"], true);
  EXPECT_EQ(wait_finished(s.port)["report"]["outcome"], "stopped");
}

// A stop that announces a body and never sends it is answered from its header.
TEST(ServerUnderAttack, TheStopDoesNotWaitForABodyThatNeverComes) {
  Running s;
  s.start_mission();
  Socket c(s.port);
  c.send(request("POST", "/api/stop", s.port, "Content-Type: application/json\r\nContent-Length: 100\r\n", "{"));
  const std::string a = c.answer();
  ASSERT_EQ(status_of(a), 200) << a;
  EXPECT_EQ(body_of(a)["stopped"], true);
  EXPECT_EQ(wait_finished(s.port)["report"]["outcome"], "stopped");
}

// Connections that say nothing, or trickle a header that never ends, hold no thread: the stop
// is still answered, and a page still loads.
TEST(ServerUnderAttack, IdleAndTricklingConnectionsDoNotHoldTheStop) {
  Running s;
  s.start_mission();
  std::vector<std::unique_ptr<Socket>> idle;
  for (int i = 0; i < 200; ++i) idle.push_back(std::make_unique<Socket>(s.port));
  for (int i = 0; i < 100; ++i) {
    auto t = std::make_unique<Socket>(s.port);
    t->send("GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\nX-Slow: a");
    idle.push_back(std::move(t));
  }
  // Keep-alive connections that asked once and then wait.
  for (int i = 0; i < 50; ++i) {
    auto k = std::make_unique<Socket>(s.port);
    k->send(request("GET", "/api/status", s.port));
    ASSERT_EQ(status_of(k->answer()), 200);
    idle.push_back(std::move(k));
  }
  Socket page(s.port);
  page.send(request("GET", "/", s.port));
  EXPECT_EQ(status_of(page.answer()), 200);
  Socket c(s.port);
  c.send(request("POST", "/api/stop", s.port));
  const std::string a = c.answer();
  ASSERT_EQ(status_of(a), 200) << a;
  EXPECT_EQ(body_of(a)["stopped"], true);
  EXPECT_EQ(wait_finished(s.port)["report"]["outcome"], "stopped");
}

// More connections than the server keeps: the oldest make way, the newest (the stop) gets in.
TEST(ServerUnderAttack, BeyondTheConnectionLimitTheOldestMakeWayForTheStop) {
  ServerOptions o;
  o.max_connections = 40;
  Running s(o);
  s.start_mission();
  std::vector<std::unique_ptr<Socket>> idle;
  for (int i = 0; i < 120; ++i) idle.push_back(std::make_unique<Socket>(s.port));
  Socket c(s.port);
  c.send(request("POST", "/api/stop", s.port));
  const std::string a = c.answer();
  ASSERT_EQ(status_of(a), 200) << a;
  EXPECT_EQ(wait_finished(s.port)["report"]["outcome"], "stopped");
  // The first ones were closed: the server answers them with the end of the connection.
  idle.front()->send(request("GET", "/api/status", s.port));
  EXPECT_EQ(idle.front()->answer(), "");
}

TEST(ServerUnderAttack, MalformedRequestsAre4xxAndTheServerServesOn) {
  Running s;
  for (const std::string& bad : {std::string("GARBAGE\r\n\r\n"), std::string("GET / HTTP/9.9\r\n\r\n"),
                                "GET / HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) + "\r\n" +
                                    std::string(20000, 'X') + ": y\r\n\r\n",
                                "POST /api/missions HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(s.port) +
                                    "\r\nContent-Type: application/json\r\nContent-Length: 99999999\r\n\r\n"}) {
    Socket c(s.port);
    c.send(bad);
    const int code = status_of(c.answer());
    EXPECT_GE(code, 400) << bad.substr(0, 60);
    EXPECT_LT(code, 500) << bad.substr(0, 60);
  }
  EXPECT_EQ(status(s.port)["phase"], "idle");
  EXPECT_EQ(s.mission.runs(), 0);
}

}  // namespace
