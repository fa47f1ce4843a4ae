#pragma once
// The network commands' names, summaries and places in `midas --help`: declared by midas-net,
// which carries them out, and by `midas`, which lists them and hands them over (network_handover.cpp).
#include <memory>
#include <string>

#include "mqtt/broker.hpp"
#include "robot/robot_link.hpp"

namespace midas::cli {

// The robot behind an MQTT broker, for `midas run --broker`: built by midas-net
// (network_in_process.cpp); `midas` hands such a run over before it would need one.
struct BrokerChoice {
  std::string url;
  mqtt::BrokerSettings settings;
  std::string prefix = "midas";
  double answer_timeout_s = 5;
};
std::shared_ptr<robot::RobotProvider> robot_behind_broker(const BrokerChoice& choice);

}  // namespace midas::cli

namespace midas::cli::network_commands {

inline constexpr const char* kServeSummary =
    "Serve the web page: goals for the person, the live view for the engineer";
inline constexpr int kServeOrder = 60;
inline constexpr const char* kComponentSummary = "Serve simulated robot components over MQTT, for `midas run --broker`";
inline constexpr int kComponentOrder = 16;

}  // namespace midas::cli::network_commands
