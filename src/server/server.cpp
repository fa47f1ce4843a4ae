#include "server/server.hpp"

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include "common/diagnostic.hpp"
#include "server/assets.hpp"
#include "server/net.hpp"
#include "server/views.hpp"

namespace midas::server {

using nlohmann::json;

struct SubmitAnswer {
  int status = 202;
  json body;
};

namespace {

constexpr std::size_t kMaxGoalLength = 500;

// Every answer of the API carries these; the page's files also its Content-Security-Policy.
void security_headers(net::Reply& r) {
  r.headers.emplace_back("X-Content-Type-Options", "nosniff");
  r.headers.emplace_back("Referrer-Policy", "no-referrer");
  r.headers.emplace_back("X-Frame-Options", "DENY");
}

net::Reply json_reply(int status, const json& body) {
  net::Reply r;
  r.status = status;
  r.body = body.dump();
  security_headers(r);
  r.headers.emplace_back("Cache-Control", "no-store");
  return r;
}

net::Reply error_reply(int status, const std::string& reason, json diagnostics = json::array()) {
  return json_reply(status, {{"error", reason}, {"diagnostics", std::move(diagnostics)}});
}

net::Handler::Decision answer(net::Reply r) { return {net::Handler::Next::Answer, std::move(r)}; }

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
    // A request's refusal is said to the person ("Did you mean ...?"): the field is in the diagnostics.
    if (!d.where.file.empty() && d.where.file != "goal") out += d.where.file + ": ";
    out += d.message;
  }
  return out.empty() ? e.what() : out;
}

// A few threads for the work that waits (a goal's planning, up to plan_wait): never the
// network thread's.
class Workers {
 public:
  explicit Workers(int n) {
    for (int i = 0; i < n; ++i) threads_.emplace_back([this] { loop(); });
  }
  ~Workers() { stop(); }
  void push(std::function<void()> job) {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
    }
    ready_.notify_one();
  }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    ready_.notify_all();
    for (auto& t : threads_) {
      if (t.joinable()) t.join();
    }
  }

 private:
  void loop() {
    for (;;) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
  }
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

// A live view's text for one event, and for the world.
std::string event_text(net::View::Kind kind, const LiveEvent& e) {
  if (kind == net::View::Kind::EventStream) {
    return "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.data.dump() + "\n\n";
  }
  return json{{"type", e.type}, {"id", e.id}, {"data", e.data}}.dump();
}

std::string world_text(net::View::Kind kind, const json& world) {
  if (kind == net::View::Kind::EventStream) return "event: world\ndata: " + world.dump() + "\n\n";
  return json{{"type", "world"}, {"data", world}}.dump();
}

}  // namespace

// The server's side of the network: what each request gets, and the live views.
struct Server::Http : net::Handler {
  explicit Http(Server& s)
      : server(s),
        listener(*this, net::ListenerOptions{s.options_.max_body_bytes, 8 * 1024, s.options_.max_connections,
                                             s.options_.request_timeout_s}),
        workers(2) {}

  Decision head(const net::Request& req) override;
  void request(net::Request req, std::function<void(net::Reply)> respond) override;
  void view_opened(const std::shared_ptr<net::View>& view, const net::Request& req) override;
  void view_message(const std::shared_ptr<net::View>& view, std::string_view text) override;
  void view_closed(net::View& view) override;

  // Who may ask: nullopt when the request may go on, else the refusal.
  std::optional<net::Reply> refusal(const net::Request& req, bool changes_state) const;
  Decision open_view(const net::Request& req, Next kind);
  // The routes of head(), by group.
  Decision post(const net::Request& req);
  net::Reply api_get(const std::string& path);
  static net::Reply page(const std::string& path);
  net::Reply with_token_cookie(const net::Request& req, net::Reply reply) const;
  std::optional<std::uint64_t> first_event(const net::Request& req) const;
  json stop();
  net::Reply queue_reply(const net::Request& req);
  void broadcast();

  struct ViewState {
    std::weak_ptr<net::View> view;
    std::uint64_t sent = 0;           // the last event id sent
    std::uint64_t world_version = 0;  // of the last world sent
  };
  // Sends the events after st.sent and the world when newer; the views' lock is held.
  static void deliver(ViewState& st, net::View& view, const PendingUpdates& u);

  Server& server;
  net::Listener listener;
  Workers workers;
  std::mutex views_mutex;
  std::map<const net::View*, ViewState> views;
  std::thread broadcaster;
};

std::optional<net::Reply> Server::Http::refusal(const net::Request& req, bool changes_state) const {
  const auto& options = server.options_;
  const std::string host = req.header_or("Host");
  // Without a token, the Host must name this server exactly, so that a web site the person
  // visits cannot reach the robot by rebinding its own name to 127.0.0.1.
  if (options.token.empty() && !host_names_this_server(host, options.host, server.port_)) {
    const std::string port = std::to_string(server.port_);
    return error_reply(403, "requests must name this server as 127.0.0.1:" + port + " or localhost:" + port);
  }
  // In both modes, what changes something comes from the page's own origin or from no page at
  // all (curl), not from another site's page (CSRF, and WebSockets know no same-origin policy).
  const auto origin = req.header("Origin");
  if (changes_state && !origin_is_own(origin.value_or(""), origin.has_value(), host)) {
    return error_reply(403, "a request from another site's page (Origin " + origin.value_or("") + ") is refused");
  }
  if (options.token.empty()) return std::nullopt;
  std::string given;
  const std::string auth = req.header_or("Authorization");
  if (auth.rfind("Bearer ", 0) == 0) given = auth.substr(7);
  if (given.empty()) given = req.param("token").value_or("");
  if (given.empty()) given = cookie_value(req.header_or("Cookie"), "midas_token");
  if (!same_secret(given, options.token)) {
    return error_reply(401, "this server needs its token: open the address printed at its start (?token=...)");
  }
  return std::nullopt;
}

json Server::Http::stop() {
  const bool was_running = server.running_;
  if (was_running) server.backend_.emergency_stop();
  // The stop first, then the queue held: after a stop nothing starts until the person goes on.
  server.queue_->hold();
  return {{"stopped", was_running}, {"mission", server.live_.mission_number()}};
}

// The queue's routes, each its own function of the server (queue_routes.cpp).
net::Reply Server::Http::queue_reply(const net::Request& req) {
  Server::QueueAnswer a;
  const std::string id = req.path.size() > 11 ? req.path.substr(11) : "";
  if (req.method == "GET" && req.path == "/api/queue") a = server.queue_list();
  else if (req.method == "DELETE" && !id.empty()) a = server.queue_cancel(id);
  else if (req.method == "POST" && req.path == "/api/queue/resume") a = server.queue_resume();
  else a = {404, {{"error", "no such queue route: GET /api/queue, DELETE /api/queue/ID, POST /api/queue/resume"},
                  {"diagnostics", json::array()}}};
  return json_reply(a.status, a.body);
}

std::optional<std::uint64_t> Server::Http::first_event(const net::Request& req) const {
  std::string from = req.header_or("Last-Event-ID");
  if (from.empty()) from = req.param("after").value_or("");
  if (from.empty()) return server.live_.last_event_id();
  if (from.find_first_not_of("0123456789") != std::string::npos || from.size() > 19) return std::nullopt;
  return std::stoull(from);
}

net::Handler::Decision Server::Http::open_view(const net::Request& req, Next kind) {
  if (!first_event(req)) return answer(error_reply(400, "after: expected an event id"));
  std::lock_guard lock(views_mutex);
  if (views.size() >= static_cast<std::size_t>(server.options_.max_views)) {
    return answer(error_reply(503, "too many live views open"));
  }
  return {kind, {}};
}

// Who may ask first, then the route: a POST, a live view, the API's answers, the page.
net::Handler::Decision Server::Http::head(const net::Request& req) {
  const bool get = req.method == "GET";
  const bool queue_route = req.path == "/api/queue" || req.path.rfind("/api/queue/", 0) == 0;
  if (!get && req.method != "POST" && !(queue_route && req.method == "DELETE"))
    return answer(error_reply(405, "only GET and POST are answered (and DELETE /api/queue/ID)"));
  // The live view's socket is opened by a GET but is a channel for the stop: it changes state.
  if (auto no = refusal(req, !get || req.path == "/api/live")) return answer(std::move(*no));
  if (queue_route) return answer(queue_reply(req));
  if (!get) return post(req);
  if (req.path == "/api/live") return open_view(req, Next::OpenWebSocket);
  if (req.path == "/api/events") return open_view(req, Next::OpenEventStream);
  const bool api = req.path.rfind("/api/", 0) == 0 || req.path == "/api";
  return answer(with_token_cookie(req, api ? api_get(req.path) : page(req.path)));
}

// The emergency stop, at once from the header (it needs no body, none is waited for), and a goal,
// whose body is read next (request()).
net::Handler::Decision Server::Http::post(const net::Request& req) {
  if (req.path == "/api/stop") return answer(with_token_cookie(req, json_reply(200, stop())));
  if (req.path != "/api/missions") return answer(error_reply(404, "no such API route"));
  if (req.header_or("Content-Type").rfind("application/json", 0) != 0) {
    return answer(error_reply(415, "the body must be JSON (Content-Type: application/json)"));
  }
  return {Next::ReadBody, {}};
}

// What the mission, its plans and the world are now.
net::Reply Server::Http::api_get(const std::string& path) {
  if (path == "/api/goals") {
    return json_reply(200, goals_json(goal_choices(server.backend_.suggested_goals(), server.backend_.world(),
                                                   server.backend_.offered_goals()),
                                      server.backend_.world()));
  }
  if (path == "/api/status") return json_reply(200, server.live_.status());
  if (path == "/api/plan") {
    json plan = server.live_.plan();
    return plan.is_null() ? error_reply(404, "no plan yet") : json_reply(200, plan);
  }
  if (path == "/api/scenario") {
    json sc = server.live_.scenario();
    return sc.is_null() ? error_reply(404, "no scenario yet") : json_reply(200, sc);
  }
  if (path == "/api/plans") return json_reply(200, server.live_.plans());
  if (path == "/api/trace") return json_reply(200, server.live_.trace());
  if (path == "/api/world") {
    json w = world_json(server.backend_.world());
    w["live"] = server.live_.live_world();
    return json_reply(200, w);
  }
  return error_reply(404, "no such API route");
}

// The page: only the embedded files, looked up by their exact path; nothing is read from disk.
net::Reply Server::Http::page(const std::string& path) {
  const Asset* a = find_asset(path);
  if (!a) return error_reply(404, "no such page");
  net::Reply reply;
  reply.status = 200;
  reply.content_type = std::string(a->content_type);
  reply.body = std::string(a->body);
  security_headers(reply);
  reply.headers.emplace_back("Content-Security-Policy",
                             "default-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; "
                             "connect-src 'self'; frame-ancestors 'none'");
  reply.headers.emplace_back("Cache-Control", "no-cache");
  return reply;
}

// The page's own requests (scripts, styles, the live view) then carry the token as a cookie.
net::Reply Server::Http::with_token_cookie(const net::Request& req, net::Reply reply) const {
  if (!server.options_.token.empty() && req.param("token")) {
    reply.headers.emplace_back("Set-Cookie",
                               "midas_token=" + server.options_.token + "; Path=/; HttpOnly; SameSite=Strict");
  }
  return reply;
}

void Server::Http::request(net::Request req, std::function<void(net::Reply)> respond) {
  // Only a goal (POST /api/missions) has a body to read.
  json body = json::parse(req.body, nullptr, false);
  if (body.is_discarded()) return respond(error_reply(400, "the body is not valid JSON"));
  if (!body.is_object() || !body.contains("goal") || !body["goal"].is_string()) {
    return respond(error_reply(400, "field goal: expected a string, as {\"goal\": \"REQUEST\"} with a request of GET /api/goals"));
  }
  std::string goal = body["goal"];
  if (goal.find_first_not_of(" \t\r\n") == std::string::npos) return respond(error_reply(422, "field goal: empty"));
  if (goal.size() > kMaxGoalLength) {
    return respond(error_reply(422, "field goal: longer than " + std::to_string(kMaxGoalLength) + " characters"));
  }
  workers.push([this, goal = std::move(goal), respond = std::move(respond)] {
    SubmitAnswer a;
    server.submit(goal, a);
    respond(json_reply(a.status, a.body));
  });
}

void Server::Http::deliver(ViewState& st, net::View& view, const PendingUpdates& u) {
  for (const auto& e : u.events) {
    if (e.id <= st.sent) continue;
    view.send(event_text(view.kind(), e));
    st.sent = e.id;
  }
  if (u.world_changed && u.world_version > st.world_version) {
    view.send(world_text(view.kind(), u.world), true);
    st.world_version = u.world_version;
  }
}

void Server::Http::view_opened(const std::shared_ptr<net::View>& view, const net::Request& req) {
  ViewState st{view, first_event(req).value_or(0), 0};
  std::lock_guard lock(views_mutex);
  // What happened since the view's first event, then (the broadcaster) what happens next.
  deliver(st, *view, server.live_.updates_after(st.sent, 0, std::chrono::milliseconds(0)));
  views[view.get()] = st;
}

void Server::Http::view_message(const std::shared_ptr<net::View>& view, std::string_view text) {
  // The page sends the stop on its live view too: a path that needs no new connection.
  json m = json::parse(text, nullptr, false);
  if (m.is_object() && m.value("type", "") == "stop") {
    view->send(json{{"type", "stopped"}, {"data", stop()}}.dump());
  }
}

void Server::Http::view_closed(net::View& view) {
  std::lock_guard lock(views_mutex);
  views.erase(&view);
}

// One thread follows the mission and hands each view what it has not had, so that views cost
// no thread. Events go at once; the world at most some twenty times a second: while the next
// picture is not due, only an event wakes the thread (a stop's PlanFailed must not wait behind
// a picture of the world).
void Server::Http::broadcast() {
  using clock = std::chrono::steady_clock;
  constexpr auto kWorldEvery = std::chrono::milliseconds(50);
  // From the first event, not from the last one when this thread starts: a thread started late
  // (a loaded machine) would otherwise never hand a view that opened early the mission's first
  // events. Each view skips what it has had.
  std::uint64_t after = 0;
  std::uint64_t world_sent = 0;
  auto world_due_at = clock::now();
  while (!server.stopping_) {
    const auto now = clock::now();
    const bool world_due = now >= world_due_at;
    const auto wait = world_due ? std::chrono::milliseconds(std::chrono::seconds(10))
                                : std::chrono::duration_cast<std::chrono::milliseconds>(world_due_at - now) +
                                      std::chrono::milliseconds(1);
    PendingUpdates u = server.live_.updates_after(
        after, world_due ? world_sent : std::numeric_limits<std::uint64_t>::max(), wait);
    if (u.closed || server.stopping_) break;
    const bool idle = world_due && u.events.empty() && !u.world_changed;
    if (u.events.empty() && !u.world_changed && !idle) continue;  // the world has become due
    {
      std::lock_guard lock(views_mutex);
      for (auto& [key, st] : views) {
        auto view = st.view.lock();
        if (!view) continue;
        deliver(st, *view, u);
        // Idle: a comment keeps an event stream open through proxies; a tick tells the page
        // that the robot is still there (it says the connection is lost after a silence).
        if (idle) view->send(view->kind() == net::View::Kind::EventStream ? ": still here\n\n" : R"({"type":"tick"})");
      }
    }
    if (!u.events.empty()) after = u.events.back().id;
    if (u.world_changed) {
      world_sent = u.world_version;
      world_due_at = clock::now() + kWorldEvery;
    }
  }
  std::lock_guard lock(views_mutex);
  for (auto& [key, st] : views) {
    if (auto view = st.view.lock()) view->close();
  }
}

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
    : backend_(backend), options_(std::move(options)), live_(backend.world()) {
  if (options_.token.empty() && !is_loopback(options_.host)) options_.token = make_token();
  queue_ = backend_.queue();
  if (!queue_) queue_ = std::make_shared<supervisor::RequestQueue>(options_.queue_capacity);
  live_.queue_capacity(queue_->capacity());
  queue_->observe(&live_);
  http_ = std::make_unique<Http>(*this);
}

Server::~Server() {
  stop();
  queue_->observe(nullptr);  // the backend's queue may outlive this server
}

int Server::bind() {
  port_ = http_->listener.bind(options_.host, options_.port);
  http_->broadcaster = std::thread([this] { http_->broadcast(); });
  return port_;
}

void Server::serve() { http_->listener.run(); }

int Server::start() {
  int port = bind();
  listener_ = std::thread([this] { serve(); });
  return port;
}

void Server::stop() {
  {
    std::lock_guard lock(handoff_mutex_);  // no run starts after this
    if (stopping_.exchange(true)) return;
  }
  live_.close();
  if (running_) backend_.emergency_stop();
  {
    std::lock_guard lock(runner_mutex_);
    if (runner_.joinable()) runner_.join();
  }
  if (http_->broadcaster.joinable()) http_->broadcaster.join();
  http_->workers.stop();
  http_->listener.stop();
  if (listener_.joinable()) listener_.join();
}

void Server::submit(const std::string& goal, SubmitAnswer& answer) {
  {
    std::unique_lock lock(handoff_mutex_);
    if (stopping_) {
      answer = {503, {{"error", "the server is shutting down"}, {"diagnostics", json::array()}}};
      return;
    }
    // A run that has reported its end and has nothing queued is about to return: wait for it
    // rather than queue behind it.
    run_ended_.wait_for(lock, std::chrono::seconds(2), [&] {
      return !running_ || live_.phase() != Phase::Finished || !queue_->waiting().empty();
    });
    if (running_) {
      lock.unlock();
      enqueue(goal, answer);
      return;
    }
    start_locked({queue_->next_id(), goal, "", false});
  }
  answer_started(goal, answer);
}

void Server::answer_started(const std::string& goal, SubmitAnswer& answer) {
  live_.wait_while_planning(options_.plan_wait);
  json status = live_.status();
  if (!status["error"].is_null()) {
    const std::string reason = status["error"]["reason"];
    const bool internal = reason.rfind("internal error", 0) == 0;
    answer = {internal ? 500 : 422, {{"error", reason}, {"diagnostics", status["error"]["diagnostics"]}}};
    return;
  }
  answer = {202, {{"mission", status["mission"]}, {"request", status["request"]}, {"goal", goal},
                  {"phase", status["phase"]}, {"goal_pddl", status["goal_pddl"]}}};
}

void Server::start_locked(supervisor::QueuedRequest first) {
  {
    std::lock_guard join(runner_mutex_);
    if (runner_.joinable()) runner_.join();  // the last run has ended (running_ is false)
    running_ = true;
    live_.begin(first.request, first.id);
    runner_ = std::thread([this, first] {
      supervisor::QueuedRequest r = first;
      for (;;) {
        try {
          backend_.run_request(r.request, live_, r.id);
        } catch (const InputError& e) {
          live_.fail(reason_of(e), diagnostics_json(e));
        } catch (const std::exception& e) {
          live_.fail(std::string("internal error: ") + e.what(), json::array());
        }
        std::lock_guard lock(handoff_mutex_);
        std::optional<supervisor::QueuedRequest> next;
        if (!stopping_) next = queue_->take_next();  // none when held (after a stop)
        if (!next) {
          running_ = false;
          run_ended_.notify_all();
          return;
        }
        r = *next;
        live_.begin(r.request, r.id);
      }
    });
  }
}

void Server::enqueue(const std::string& goal, SubmitAnswer& answer) {
  auto refused = [&](int status, const std::string& why, json diagnostics = json::array()) {
    answer = {status, {{"error", why}, {"diagnostics", std::move(diagnostics)}, {"mission", live_.mission_number()}}};
  };
  if (queue_->capacity() == 0) {
    return refused(409, "a mission is running (" + live_.status()["goal"].get<std::string>() +
                            "): wait for its end or press the emergency stop");
  }
  supervisor::Mission::Read read;
  try {
    read = backend_.read_request(goal);  // a request that cannot be done is refused now, not when its turn comes
  } catch (const InputError& e) {
    return refused(422, reason_of(e), diagnostics_json(e));
  }
  std::optional<supervisor::QueuedRequest> added;
  {
    std::unique_lock lock(handoff_mutex_);
    if (stopping_) return refused(503, "the server is shutting down");
    if (!running_) {  // the run ended while the request was read: it starts now instead
      start_locked({queue_->next_id(), goal, read.said, read.urgent});
      lock.unlock();
      return answer_started(goal, answer);
    }
    added = queue_->add(goal, read.said, read.urgent);
  }
  if (!added) {
    return refused(429, "the queue is full: " + std::to_string(queue_->capacity()) +
                            " requests wait already; wait for one to start, or cancel one (DELETE /api/queue/ID)");
  }
  std::size_t position = 0;
  const auto waiting = queue_->waiting();
  for (std::size_t i = 0; i < waiting.size(); ++i)
    if (waiting[i].id == added->id) position = i + 1;
  answer = {202,
            {{"queued", true},
             {"request", added->id},
             {"goal", goal},
             {"said", added->said},
             {"urgent", added->urgent},
             {"position", position},
             {"held", queue_->held()},
             {"mission", live_.mission_number()}}};
}

}  // namespace midas::server
