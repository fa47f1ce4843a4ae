// midas-net carries out the network commands itself (see network_handover.cpp for `midas`).
#include "cli/command.hpp"
#include "cli/network_commands.hpp"
#include "mqtt/mqtt_link.hpp"

namespace midas::cli {

void hand_over_to_network_program() {}

std::shared_ptr<robot::RobotProvider> robot_behind_broker(const BrokerChoice& choice) {
  mqtt::RemoteOptions r;
  r.broker = mqtt::broker_options(choice.url, choice.settings);
  r.prefix = choice.prefix;
  r.answer_timeout_s = choice.answer_timeout_s;
  return mqtt::robot_behind_broker(std::move(r));
}

}  // namespace midas::cli
