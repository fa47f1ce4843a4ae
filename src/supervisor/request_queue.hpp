#pragma once
// The requests the person gives while the robot is busy (issue 19.3, docs/supervisor.md): kept in
// order, each with an id, bounded, cancellable. The mission takes the next one when a request
// ends (reached, failed, no plan), weighs folding one into the running goal between actions, and
// lets an urgent one preempt; after an emergency stop the queue is held: nothing starts until the
// person goes on. Every method is thread-safe and short (no planning, no waiting under the lock):
// the emergency stop holds the queue from any thread without waiting for the mission.
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace midas::supervisor {

struct QueuedRequest {
  int id = 0;
  std::string request;  // as the person gave it ("bring the book to me")
  std::string said;     // in the person's words (its confirm sentence); empty: the request itself
  bool urgent = false;  // requests.yaml's `urgent: true`: it preempts the running request
};

// Told of every change of the queue (on the thread that changed it, the queue's lock held: copy,
// do not call back into the queue).
class QueueObserver {
 public:
  virtual ~QueueObserver() = default;
  virtual void queue_changed(const std::vector<QueuedRequest>& waiting, bool held) = 0;
};

class RequestQueue {
 public:
  explicit RequestQueue(std::size_t capacity = 8) : capacity_(capacity) {}
  RequestQueue(const RequestQueue&) = delete;
  RequestQueue& operator=(const RequestQueue&) = delete;

  // A new id for a request that starts at once (ids are shared with the queued ones).
  int next_id();
  // Appends a request; nullopt when `capacity` requests are waiting already.
  std::optional<QueuedRequest> add(std::string request, std::string said, bool urgent);
  // Removes a waiting request; false when no request of that id waits.
  bool cancel(int id);
  // Puts a request back at the front (one set aside for an urgent request); ignores the bound:
  // it was taken from this queue or was running.
  void put_front(QueuedRequest r);
  // The next request to start: the first urgent one, else the first; nullopt when none waits or
  // the queue is held.
  std::optional<QueuedRequest> take_next();
  // The first urgent request (not when held); the mission asks at every tick.
  std::optional<QueuedRequest> take_urgent();
  // The first waiting request that is not urgent and whose id is above `after` (each is weighed
  // for a merge once); nullopt when held.
  std::optional<QueuedRequest> first_after(int after) const;
  // Takes a request of that id out of the queue (merged into the running one); false when gone.
  bool take(int id);

  // After an emergency stop: nothing starts by itself until resume(). Holding an empty queue
  // holds nothing (false).
  bool hold();
  void resume();
  bool held() const;

  std::vector<QueuedRequest> waiting() const;
  std::size_t capacity() const { return capacity_; }
  void observe(QueueObserver* observer);

 private:
  void changed_locked();
  mutable std::mutex mutex_;
  std::size_t capacity_;
  std::vector<QueuedRequest> waiting_;
  bool held_ = false;
  int last_id_ = 0;
  QueueObserver* observer_ = nullptr;
};

}  // namespace midas::supervisor
