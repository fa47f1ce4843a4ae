// The queue's routes (docs/web.md, "Requests while busy"): the waiting requests, one cancelled,
// the queue resumed after a stop. A goal given while busy is queued by POST /api/missions
// (Server::enqueue); the stop holds the queue (Server::Http::stop).
#include "server/server.hpp"

namespace midas::server {

using nlohmann::json;

namespace {

json error_body(const std::string& why) { return {{"error", why}, {"diagnostics", json::array()}}; }

}  // namespace

Server::QueueAnswer Server::queue_list() const { return {200, live_.queue()}; }

Server::QueueAnswer Server::queue_cancel(std::string_view id_text) {
  if (id_text.empty() || id_text.size() > 9 || id_text.find_first_not_of("0123456789") != std::string_view::npos)
    return {400, error_body("expected a request id, as DELETE /api/queue/3 (the ids of GET /api/queue)")};
  const int id = std::stoi(std::string(id_text));
  if (queue_->cancel(id)) return {200, {{"cancelled", id}, {"queue", live_.queue()}}};
  if (running_ && id == live_.request_id())
    return {409, error_body("request " + std::to_string(id) +
                            " is running, not waiting: the emergency stop stops it (POST /api/stop)")};
  return {404, error_body("no request " + std::to_string(id) +
                          " waits in the queue: it may have started, been taken on the same trip as another, "
                          "or been cancelled")};
}

Server::QueueAnswer Server::queue_resume() {
  std::optional<supervisor::QueuedRequest> next;
  {
    std::lock_guard lock(handoff_mutex_);
    if (stopping_) return {503, error_body("the server is shutting down")};
    queue_->resume();
    if (!running_) {
      next = queue_->take_next();
      if (next) start_locked(*next);
    }
  }
  return {200, {{"resumed", true}, {"started", next ? json(next->id) : json(nullptr)}, {"queue", live_.queue()}}};
}

}  // namespace midas::server
