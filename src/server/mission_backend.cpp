// The real mission behind the server: supervisor::Mission as it is.
#include "server/mission_backend.hpp"

namespace midas::server {
namespace {

class RealMission : public MissionBackend {
 public:
  RealMission(const std::string& robot_dir, supervisor::MissionOptions options)
      : queue_(options.queue), mission_(robot_dir, std::move(options)) {}
  const world::World& world() const override { return mission_.world(); }
  std::vector<std::string> suggested_goals() const override { return mission_.suggested_goals(); }
  std::vector<supervisor::Mission::Offered> offered_goals() const override { return mission_.offered_goals(); }
  supervisor::MissionReport run(std::string_view goal, supervisor::MissionObserver& observer) override {
    return mission_.run(goal, observer);
  }
  supervisor::MissionReport run_request(std::string_view goal, supervisor::MissionObserver& observer, int id) override {
    return mission_.run(goal, observer, id);
  }
  supervisor::Mission::Read read_request(std::string_view goal) const override { return mission_.read_request(goal); }
  std::shared_ptr<supervisor::RequestQueue> queue() const override { return queue_; }
  void emergency_stop() override { mission_.emergency_stop(); }

 private:
  std::shared_ptr<supervisor::RequestQueue> queue_;
  supervisor::Mission mission_;
};

}  // namespace

std::unique_ptr<MissionBackend> make_mission_backend(const std::string& robot_dir, supervisor::MissionOptions options) {
  return std::make_unique<RealMission>(robot_dir, std::move(options));
}

}  // namespace midas::server
