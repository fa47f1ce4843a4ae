#include "robot/sim_link.hpp"

#include "robot/sim_robot.hpp"

namespace midas::robot {
namespace {

class SimLink final : public RobotLink {
 public:
  explicit SimLink(const RobotSetup& s) : robot_(s.description, s.world, s.routes) { robot_.add_faults(s.faults); }
  CommandPort& port() override { return robot_; }

 private:
  SimRobot robot_;
};

class SimProvider final : public RobotProvider {
 public:
  std::unique_ptr<RobotLink> open(const RobotSetup& setup) override { return std::make_unique<SimLink>(setup); }
  bool injects_faults() const override { return true; }
};

}  // namespace

std::shared_ptr<RobotProvider> simulated_robot() { return std::make_shared<SimProvider>(); }

}  // namespace midas::robot
