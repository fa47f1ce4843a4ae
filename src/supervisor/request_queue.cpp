#include "supervisor/request_queue.hpp"

#include <algorithm>

namespace midas::supervisor {

int RequestQueue::next_id() {
  std::lock_guard lock(mutex_);
  return ++last_id_;
}

std::optional<QueuedRequest> RequestQueue::add(std::string request, std::string said, bool urgent) {
  std::lock_guard lock(mutex_);
  if (waiting_.size() >= capacity_) return std::nullopt;
  QueuedRequest r{++last_id_, std::move(request), std::move(said), urgent};
  waiting_.push_back(r);
  changed_locked();
  return r;
}

bool RequestQueue::cancel(int id) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(waiting_.begin(), waiting_.end(), [&](const QueuedRequest& r) { return r.id == id; });
  if (it == waiting_.end()) return false;
  waiting_.erase(it);
  if (waiting_.empty()) held_ = false;  // nothing left to hold
  changed_locked();
  return true;
}

bool RequestQueue::take(int id) { return cancel(id); }

void RequestQueue::put_front(QueuedRequest r) {
  std::lock_guard lock(mutex_);
  waiting_.insert(waiting_.begin(), std::move(r));
  changed_locked();
}

std::optional<QueuedRequest> RequestQueue::take_next() {
  std::lock_guard lock(mutex_);
  if (held_ || waiting_.empty()) return std::nullopt;
  auto it = std::find_if(waiting_.begin(), waiting_.end(), [](const QueuedRequest& r) { return r.urgent; });
  if (it == waiting_.end()) it = waiting_.begin();
  QueuedRequest r = std::move(*it);
  waiting_.erase(it);
  changed_locked();
  return r;
}

std::optional<QueuedRequest> RequestQueue::take_urgent() {
  std::lock_guard lock(mutex_);
  if (held_) return std::nullopt;
  auto it = std::find_if(waiting_.begin(), waiting_.end(), [](const QueuedRequest& r) { return r.urgent; });
  if (it == waiting_.end()) return std::nullopt;
  QueuedRequest r = std::move(*it);
  waiting_.erase(it);
  changed_locked();
  return r;
}

std::optional<QueuedRequest> RequestQueue::first_after(int after) const {
  std::lock_guard lock(mutex_);
  if (held_) return std::nullopt;
  for (const QueuedRequest& r : waiting_)
    if (!r.urgent && r.id > after) return r;
  return std::nullopt;
}

bool RequestQueue::hold() {
  std::lock_guard lock(mutex_);
  if (waiting_.empty() || held_) return held_;
  held_ = true;
  changed_locked();
  return true;
}

void RequestQueue::resume() {
  std::lock_guard lock(mutex_);
  if (!held_) return;
  held_ = false;
  changed_locked();
}

bool RequestQueue::held() const {
  std::lock_guard lock(mutex_);
  return held_;
}

std::vector<QueuedRequest> RequestQueue::waiting() const {
  std::lock_guard lock(mutex_);
  return waiting_;
}

void RequestQueue::observe(QueueObserver* observer) {
  std::lock_guard lock(mutex_);
  observer_ = observer;
  changed_locked();
}

void RequestQueue::changed_locked() {
  if (observer_) observer_->queue_changed(waiting_, held_);
}

}  // namespace midas::supervisor
