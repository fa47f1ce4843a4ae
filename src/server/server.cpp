#include "server/server.hpp"

#include <httplib.h>

#include <sys/socket.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>

#include "common/diagnostic.hpp"
#include "server/assets.hpp"
#include "server/request_guard.hpp"
#include "server/views.hpp"

namespace midas::server {

using nlohmann::json;

struct Server::Http {
  httplib::Server server;
};

struct SubmitAnswer {
  int status = 202;
  json body;
};

namespace {

constexpr std::size_t kMaxGoalLength = 500;

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& reason, json diagnostics = json::array()) {
  send_json(res, status, {{"error", reason}, {"diagnostics", std::move(diagnostics)}});
}

json diagnostics_json(const InputError& e) {
  json out = json::array();
  for (const auto& d : e.diagnostics()) {
    out.push_back({{"file", d.where.file.str()}, {"line", d.where.line}, {"column", d.where.column},
                   {"message", d.message}});
  }
  return out;
}

// The reason of an input error in one line per diagnostic, without source excerpts.
std::string reason_of(const InputError& e) {
  std::string out;
  for (const auto& d : e.diagnostics()) {
    if (!out.empty()) out += "; ";
    if (!d.where.file.empty()) out += d.where.file + ": ";
    out += d.message;
  }
  return out.empty() ? e.what() : out;
}

bool is_json_body(const httplib::Request& req) {
  const std::string type = req.get_header_value("Content-Type");
  return type.rfind("application/json", 0) == 0;
}

}  // namespace

std::string make_token() {
  std::random_device random;
  std::string out;
  for (int i = 0; i < 4; ++i) {
    char part[9];
    std::snprintf(part, sizeof part, "%08x", static_cast<unsigned>(random()));
    out += part;
  }
  return out;
}

Server::Server(MissionBackend& backend, ServerOptions options)
    : backend_(backend), options_(std::move(options)), live_(backend.world()), http_(std::make_unique<Http>()) {
  if (options_.token.empty() && !is_loopback(options_.host)) options_.token = make_token();
  routes();
}

Server::~Server() { stop(); }

int Server::bind() {
  auto& s = http_->server;
  // cpp-httplib sets SO_REUSEPORT, with which a second server binds the same port and the
  // kernel splits the connections (stops included) between the two: only SO_REUSEADDR.
  s.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  errno = 0;
  if (options_.port == 0) {
    port_ = s.bind_to_any_port(options_.host);
  } else if (s.bind_to_port(options_.host, options_.port)) {
    port_ = options_.port;
  } else {
    port_ = -1;
  }
  if (port_ <= 0) {
    const int why = errno;
    std::string reason = "cannot listen on " + options_.host + ":" + std::to_string(options_.port);
    if (why == EADDRINUSE) {
      reason += ": address already in use (another midas serve, or another program, listens there)";
    } else if (why != 0) {
      reason += std::string(": ") + std::strerror(why);
    }
    throw std::runtime_error(reason);
  }
  return port_;
}

void Server::serve() { http_->server.listen_after_bind(); }

int Server::start() {
  int port = bind();
  listener_ = std::thread([this] { serve(); });
  return port;
}

void Server::stop() {
  if (stopping_.exchange(true)) return;
  live_.close();
  if (running_) backend_.emergency_stop();
  {
    std::lock_guard lock(runner_mutex_);
    if (runner_.joinable()) runner_.join();
  }
  http_->server.stop();
  if (listener_.joinable()) listener_.join();
}

void Server::submit(const std::string& goal, SubmitAnswer& answer) {
  {
    std::lock_guard lock(runner_mutex_);
    if (stopping_) {
      answer = {503, {{"error", "the server is shutting down"}, {"diagnostics", json::array()}}};
      return;
    }
    // A run that has reported its end is about to return: wait for it rather than refuse.
    if (running_ && live_.phase() == Phase::Finished && runner_.joinable()) runner_.join();
    if (running_) {
      json status = live_.status();
      answer = {409,
                {{"error", "a mission is running (" + status["goal"].get<std::string>() +
                               "): wait for its end or press the emergency stop"},
                 {"diagnostics", json::array()},
                 {"mission", status["mission"]}}};
      return;
    }
    if (runner_.joinable()) runner_.join();
    running_ = true;
    live_.begin(goal);
    runner_ = std::thread([this, goal] {
      try {
        backend_.run(goal, live_);
      } catch (const InputError& e) {
        live_.fail(reason_of(e), diagnostics_json(e));
      } catch (const std::exception& e) {
        live_.fail(std::string("internal error: ") + e.what(), json::array());
      }
      running_ = false;
    });
  }
  live_.wait_while_planning(options_.plan_wait);
  json status = live_.status();
  if (!status["error"].is_null()) {
    const std::string reason = status["error"]["reason"];
    const bool internal = reason.rfind("internal error", 0) == 0;
    answer = {internal ? 500 : 422, {{"error", reason}, {"diagnostics", status["error"]["diagnostics"]}}};
    return;
  }
  answer = {202, {{"mission", status["mission"]}, {"goal", goal}, {"phase", status["phase"]}, {"goal_pddl", status["goal_pddl"]}}};
}

void Server::routes() {
  auto& s = http_->server;
  s.set_payload_max_length(options_.max_body_bytes);
  // Small answers: without this, Nagle's algorithm and delayed ACKs add 40 ms to each.
  s.set_tcp_nodelay(true);
  s.set_read_timeout(std::chrono::seconds(5));
  s.set_keep_alive_timeout(5);
  const auto threads = static_cast<std::size_t>(options_.max_streams) + 8;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  s.set_default_headers({{"X-Content-Type-Options", "nosniff"},
                         {"Referrer-Policy", "no-referrer"},
                         {"X-Frame-Options", "DENY"}});

  // Every request: the token when one is set; otherwise a Host header that names this server
  // exactly, so that a web site the person visits cannot reach the robot by rebinding its own
  // name to 127.0.0.1. And in both modes, a request that changes something must come from the
  // page's own origin (or from no page at all: curl), not from another site's (CSRF).
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const std::string host = req.get_header_value("Host");
    if (options_.token.empty() && !host_names_this_server(host, options_.host, port_)) {
      send_error(res, 403, "requests must name this server as 127.0.0.1:" + std::to_string(port_) +
                               " or localhost:" + std::to_string(port_));
      return httplib::Server::HandlerResponse::Handled;
    }
    if (req.method != "GET" && req.method != "HEAD" &&
        !origin_is_own(req.get_header_value("Origin"), req.has_header("Origin"), host)) {
      send_error(res, 403, "a request from another site's page (Origin " + req.get_header_value("Origin") +
                               ") is refused");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (options_.token.empty()) return httplib::Server::HandlerResponse::Unhandled;
    std::string given;
    const std::string auth = req.get_header_value("Authorization");
    if (auth.rfind("Bearer ", 0) == 0) given = auth.substr(7);
    if (given.empty() && req.has_param("token")) given = req.get_param_value("token");
    if (given.empty()) given = cookie_value(req.get_header_value("Cookie"), "midas_token");
    if (!same_secret(given, options_.token)) {
      send_error(res, 401, "this server needs its token: open the address printed at its start (?token=...)");
      return httplib::Server::HandlerResponse::Handled;
    }
    // The page's own requests (scripts, styles) then carry it as a cookie.
    if (req.has_param("token")) {
      res.set_header("Set-Cookie", "midas_token=" + options_.token + "; Path=/; HttpOnly; SameSite=Strict");
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    switch (res.status) {
      case 413: send_error(res, 413, "the request body is too large"); break;
      case 404: send_error(res, 404, "no such page"); break;
      case 400: send_error(res, 400, "malformed request"); break;
      default: send_error(res, res.status, "request failed"); break;
    }
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    send_error(res, 500, "internal error");
  });

  s.Get("/api/goals", [this](const httplib::Request&, httplib::Response& res) {
    send_json(res, 200, goals_json(goal_choices(backend_.suggested_goals(), backend_.world()), backend_.world()));
  });
  s.Post("/api/missions", [this](const httplib::Request& req, httplib::Response& res) {
    if (!is_json_body(req)) return send_error(res, 415, "the body must be JSON (Content-Type: application/json)");
    json body = json::parse(req.body, nullptr, false);
    if (body.is_discarded()) return send_error(res, 400, "the body is not valid JSON");
    if (!body.is_object() || !body.contains("goal") || !body["goal"].is_string()) {
      return send_error(res, 400, "field goal: expected a string, as {\"goal\": \"bring migralgine to the person\"}");
    }
    const std::string goal = body["goal"];
    if (goal.find_first_not_of(" \t\r\n") == std::string::npos) return send_error(res, 422, "field goal: empty");
    if (goal.size() > kMaxGoalLength) {
      return send_error(res, 422, "field goal: longer than " + std::to_string(kMaxGoalLength) + " characters");
    }
    SubmitAnswer answer;
    submit(goal, answer);
    send_json(res, answer.status, answer.body);
  });
  s.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) { send_json(res, 200, live_.status()); });
  s.Get("/api/plan", [this](const httplib::Request&, httplib::Response& res) {
    json plan = live_.plan();
    if (plan.is_null()) return send_error(res, 404, "no plan yet");
    send_json(res, 200, plan);
  });
  s.Get("/api/scenario", [this](const httplib::Request&, httplib::Response& res) {
    json sc = live_.scenario();
    if (sc.is_null()) return send_error(res, 404, "no scenario yet");
    send_json(res, 200, sc);
  });
  s.Get("/api/trace", [this](const httplib::Request&, httplib::Response& res) { send_json(res, 200, live_.trace()); });
  s.Get("/api/world", [this](const httplib::Request&, httplib::Response& res) {
    json w = world_json(backend_.world());
    w["live"] = live_.live_world();
    send_json(res, 200, w);
  });
  s.Post("/api/stop", [this](const httplib::Request&, httplib::Response& res) {
    const bool was_running = running_;
    if (was_running) backend_.emergency_stop();
    send_json(res, 200, {{"stopped", was_running}, {"mission", live_.mission_number()}});
  });
  s.Get("/api/events", [this](const httplib::Request& req, httplib::Response& res) {
    if (streams_.fetch_add(1) >= options_.max_streams) {
      streams_.fetch_sub(1);
      return send_error(res, 503, "too many live streams open");
    }
    std::uint64_t after = live_.last_event_id();
    std::string from = req.get_header_value("Last-Event-ID");
    if (from.empty() && req.has_param("after")) from = req.get_param_value("after");
    if (!from.empty()) {
      try {
        after = std::stoull(from);
      } catch (const std::exception&) {
        streams_.fetch_sub(1);
        return send_error(res, 400, "after: expected an event id");
      }
    }
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, after, world_version = std::uint64_t{0}](std::size_t, httplib::DataSink& sink) mutable {
          PendingUpdates u = live_.updates_after(after, world_version, std::chrono::seconds(10));
          if (u.closed || stopping_) {
            sink.done();
            return true;
          }
          std::string out;
          for (const auto& e : u.events) {
            out += "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.data.dump() + "\n\n";
            after = e.id;
          }
          if (u.world_changed) out += "event: world\ndata: " + u.world.dump() + "\n\n";
          world_version = u.world_version;
          if (out.empty()) out = ": still here\n\n";
          if (!sink.write(out.data(), out.size())) return false;
          // A moving robot changes the world every tick: at most some twenty pictures a second.
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          return true;
        },
        [this](bool) { streams_.fetch_sub(1); });
  });
  s.Get("/api/.*", [](const httplib::Request&, httplib::Response& res) { send_error(res, 404, "no such API route"); });
  // The page: only the embedded files, looked up by their exact path; nothing is read from disk.
  s.Get(".*", [](const httplib::Request& req, httplib::Response& res) {
    const Asset* a = find_asset(req.path);
    if (!a) return send_error(res, 404, "no such page");
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; "
                   "connect-src 'self'; frame-ancestors 'none'");
    res.set_header("Cache-Control", "no-cache");
    res.set_content(std::string(a->body), std::string(a->content_type));
  });
}

}  // namespace midas::server
