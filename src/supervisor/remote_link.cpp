#include "supervisor/remote_link.hpp"

#include "mqtt/broker.hpp"
#include "mqtt/remote_robot.hpp"

namespace midas::supervisor {

namespace {

class MqttLink final : public RemoteLink {
 public:
  MqttLink(const world::World& world, mqtt::RemoteOptions options) : robot_(world, std::move(options)) {}
  void start() { robot_.start(); }
  robot::CommandPort& port() override { return robot_; }
  void publish_world() override { robot_.publish_world(); }
  bool link_lost() const override { return robot_.link_lost(); }
  std::string link_error() const override { return robot_.link_error(); }

 private:
  mqtt::RemoteRobot robot_;
};

}  // namespace

std::unique_ptr<RemoteLink> open_remote_link(const world::World& world, const MissionOptions& o) {
  mqtt::RemoteOptions r;
  r.broker = mqtt::broker_options(o.broker, o.broker_settings);
  r.prefix = o.broker_prefix;
  r.answer_timeout_s = o.answer_timeout_s;
  auto link = std::make_unique<MqttLink>(world, std::move(r));
  link->start();
  return link;
}

}  // namespace midas::supervisor
