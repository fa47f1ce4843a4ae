#pragma once
// A stand-in for supervisor::Mission that plays a mission through the observer: the SAM plan of
// the seed's Table 2 (with the chosen item), its scenario translated with examples/sam's handler
// library, the states one after the other, the base driving between waypoints of a small
// hand-made apartment, display messages, and the end. Stops when told to. For the server's
// tests, before and beside the real mission.
#include <atomic>
#include <string>
#include <vector>

#include "server/mission_backend.hpp"

namespace midas::server::doubles {

// Two rooms joined by a door; pt1 start, table at pt2, shelf at pt4, the person at pt5.
world::World double_world();

class MissionDouble : public MissionBackend {
 public:
  // `time_scale`: simulated seconds per wall second (a state lasts 1 s, the base drives 0.5 m/s).
  explicit MissionDouble(double time_scale, std::string sam_dir = MIDAS_SOURCE_DIR "/examples/sam");

  const world::World& world() const override { return world_; }
  std::vector<std::string> suggested_goals() const override;
  supervisor::MissionReport run(std::string_view goal, supervisor::MissionObserver& observer) override;
  void emergency_stop() override { stop_ = true; }

  int runs() const { return runs_; }

 private:
  world::World world_;
  double time_scale_;
  std::string sam_dir_;
  std::atomic<bool> stop_{false};
  std::atomic<int> runs_{0};
};

}  // namespace midas::server::doubles
