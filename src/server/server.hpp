#pragma once
// `midas serve`: the page and its JSON API over HTTP, its live view over a WebSocket
// (docs/web.md). One mission object, one run at a time on a thread of its own; a second goal
// submitted while one runs is refused (409). The network is net::Listener's (Boost.Beast).
//
//   midas::server::Server server(backend, options);
//   int port = server.bind();   // throws std::runtime_error when the address cannot be bound
//   server.serve();             // blocks until stop() (any thread)
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

#include "server/live_mission.hpp"
#include "server/mission_backend.hpp"
#include "server/request_guard.hpp"

namespace midas::server {

struct SubmitAnswer;

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;              // 0: any free port
  // Required from every request when not empty. Bound to an address other than loopback, the
  // server makes one up when none is given.
  std::string token;
  std::size_t max_body_bytes = 16 * 1024;
  // How long a submit waits for the plan before answering 202 with phase "planning".
  std::chrono::milliseconds plan_wait{std::chrono::seconds(10)};
  // Live views open at once (the page's WebSockets and /api/events streams; 503 beyond). A
  // view costs a socket, not a thread, and the stop never waits for one.
  int max_views = 64;
  // Open connections at most; beyond, the oldest that is not a live view is closed to make
  // room (net::ListenerOptions).
  std::size_t max_connections = 1000;
  // How long a request's header and body may take, and a connection may stay idle.
  int request_timeout_s = 5;
  // Requests that may wait while a mission runs (beyond: 429); 0: none, a goal while busy is
  // refused (409). Used when the backend keeps no queue of its own (MissionBackend::queue()).
  std::size_t queue_capacity = 8;
};

// 32 hex digits from the system's random device.
std::string make_token();

class Server {
 public:
  Server(MissionBackend& backend, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  int bind();
  void serve();
  // bind() and serve() on a thread of the server's own (for tests); returns the port.
  int start();
  // Any thread: stops a running mission, ends the streams, stops listening.
  void stop();

  int port() const { return port_; }
  const std::string& token() const { return options_.token; }
  LiveMission& live() { return live_; }
  supervisor::RequestQueue& queue() { return *queue_; }

  // The queue's routes (queue_routes.cpp): GET /api/queue, DELETE /api/queue/ID,
  // POST /api/queue/resume. Status and JSON body.
  struct QueueAnswer {
    int status = 200;
    nlohmann::json body;
  };
  QueueAnswer queue_list() const;
  QueueAnswer queue_cancel(std::string_view id_text);
  QueueAnswer queue_resume();

 private:
  struct Http;
  void submit(const std::string& goal, SubmitAnswer& answer);
  // A goal given while a mission runs: read, then queued (202), or refused (422, 429, 409).
  void enqueue(const std::string& goal, SubmitAnswer& answer);
  // The answer to a goal started now: 202 once planned (or after plan_wait), 422 refused.
  void answer_started(const std::string& goal, SubmitAnswer& answer);
  // Starts a run of `first` on the runner thread, then of each request the queue gives when it
  // ends (not after a stop: the queue is held). handoff_mutex_ held.
  void start_locked(supervisor::QueuedRequest first);

  MissionBackend& backend_;
  ServerOptions options_;
  LiveMission live_;
  std::unique_ptr<Http> http_;
  int port_ = 0;
  std::atomic<bool> stopping_{false};
  std::shared_ptr<supervisor::RequestQueue> queue_;
  std::mutex runner_mutex_;
  std::thread runner_;
  std::atomic<bool> running_{false};
  // Whether a mission runs and what the queue holds change together under this lock, so that a
  // request is never queued just as the run ends without it (the runner takes the next here).
  std::mutex handoff_mutex_;
  std::condition_variable run_ended_;
  std::thread listener_;
};

}  // namespace midas::server
