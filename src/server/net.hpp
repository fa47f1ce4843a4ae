#pragma once
// The network side of `midas serve`, on Boost.Beast (docs/web.md, "Why Boost.Beast"). One thread
// runs every socket: an idle or slow connection costs a socket and a few hundred bytes, never a
// thread, so no number of them can hold up the emergency stop. Knows HTTP/1.1, WebSocket and
// event streams, nothing of missions: the Handler decides what each request gets.
//
//   net::Listener listener(handler, options);
//   int port = listener.bind("127.0.0.1", 8080);  // throws std::runtime_error (in use, ...)
//   listener.run();                                // blocks until stop() (any thread)
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace midas::server::net {

struct Request {
  std::string method;  // "GET", "POST", ...
  std::string target;  // as sent: "/api/events?after=3"
  std::string path;    // the target before '?', not decoded
  std::vector<std::pair<std::string, std::string>> query;    // decoded
  std::vector<std::pair<std::string, std::string>> headers;  // as sent
  std::string body;    // empty until the body has been read

  // The first header of that name (case-insensitive), or nullopt.
  std::optional<std::string> header(std::string_view name) const;
  std::string header_or(std::string_view name, std::string fallback = {}) const;
  std::optional<std::string> param(std::string_view name) const;
};

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

// A live view: a WebSocket (/api/live) or an event stream (/api/events). The listener keeps it
// open; the handler keeps a weak_ptr and sends to it from any thread.
class View {
 public:
  enum class Kind { WebSocket, EventStream };
  virtual ~View() = default;
  virtual Kind kind() const = 0;
  // Any thread; written in order. A `replaceable` text (the latest world) still waiting to be
  // written is replaced by the next replaceable one, so a slow reader gets the newest picture,
  // not a backlog. A reader too slow for even that is closed.
  virtual void send(std::string text, bool replaceable = false) = 0;
  // Any thread.
  virtual void close() = 0;
};

class Handler {
 public:
  virtual ~Handler() = default;
  enum class Next { Answer, ReadBody, OpenWebSocket, OpenEventStream };
  struct Decision {
    Next next = Next::Answer;
    Reply reply;  // when Answer
  };
  // The network thread, as soon as a request's header is read and before its body: the
  // emergency stop and every refusal are answered here, without waiting for a body that may
  // never come. Must not block.
  virtual Decision head(const Request& request) = 0;
  // The network thread, the body read (after ReadBody). `respond` may be called from any
  // thread, once; blocking work belongs on a thread of the handler's.
  virtual void request(Request request, std::function<void(Reply)> respond) = 0;
  // The network thread: a view opened (OpenWebSocket, OpenEventStream), a text message from a
  // WebSocket view, a view closed.
  virtual void view_opened(const std::shared_ptr<View>& view, const Request& request) = 0;
  virtual void view_message(const std::shared_ptr<View>& view, std::string_view text) = 0;
  virtual void view_closed(View& view) = 0;
};

struct ListenerOptions {
  std::size_t max_body_bytes = 16 * 1024;
  std::size_t max_header_bytes = 8 * 1024;
  // Open connections (views included); beyond, the oldest connection that is not a live view
  // is closed to make room, so that a new one (the stop) always gets in. Kept below the
  // process's limit on open files.
  std::size_t max_connections = 1000;
  // How long a connection may take to send a request's header and body, and may stay idle
  // between requests.
  int request_timeout_s = 5;
};

class Listener {
 public:
  Listener(Handler& handler, ListenerOptions options);
  ~Listener();
  Listener(const Listener&) = delete;
  Listener& operator=(const Listener&) = delete;

  // Listens on host:port (0: any free port) and returns the port. The address is not shared
  // (no SO_REUSEPORT): a second server on the same port fails here, with the reason.
  int bind(const std::string& host, int port);
  // Serves on the calling thread until stop().
  void run();
  // Any thread: closes every connection and makes run() return.
  void stop();
  // Runs `task` on the network thread.
  void post(std::function<void()> task);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace midas::server::net
