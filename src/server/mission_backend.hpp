#pragma once
// What the web server needs of a mission: the world it runs in, the goals worth offering, a
// blocking run that reports through a MissionObserver, and a thread-safe emergency stop.
// supervisor::Mission is the real one (make_mission_backend); tests give the server a double.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "supervisor/mission.hpp"
#include "world/world_model.hpp"

namespace midas::server {

class MissionBackend {
 public:
  virtual ~MissionBackend() = default;
  virtual const world::World& world() const = 0;
  virtual std::vector<std::string> suggested_goals() const = 0;
  // The same in the package's words; empty: the page words them from the world's names.
  virtual std::vector<supervisor::Mission::Offered> offered_goals() const { return {}; }
  // Blocking, on the caller's thread. Throws InputError when the goal does not parse or names
  // unknown things.
  virtual supervisor::MissionReport run(std::string_view goal, supervisor::MissionObserver& observer) = 0;
  // The same for a request with its id (docs/web.md, the queue); a backend with a queue of its
  // own (queue()) goes on with the queued requests in the same run.
  virtual supervisor::MissionReport run_request(std::string_view goal, supervisor::MissionObserver& observer, int /*id*/) {
    return run(goal, observer);
  }
  // What a request is (in the person's words, urgent or not), without running it: a goal given
  // while busy is read before it is queued. Throws InputError as run() does.
  virtual supervisor::Mission::Read read_request(std::string_view /*goal*/) const { return {}; }
  // The queue the mission itself follows (merges, preemption, the next request on the same
  // robot); null: the server keeps one and starts each queued request as a new run.
  virtual std::shared_ptr<supervisor::RequestQueue> queue() const { return nullptr; }
  // Any thread.
  virtual void emergency_stop() = 0;
};

// The real mission over `robot_dir` (domain.pddl, handlers.yaml, world.yaml). Throws InputError
// for a bad file.
std::unique_ptr<MissionBackend> make_mission_backend(const std::string& robot_dir,
                                                     supervisor::MissionOptions options);

}  // namespace midas::server
