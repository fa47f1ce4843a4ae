#pragma once
// The flags that log in to an MQTT broker, the same for `midas run` and `midas component`
// (docs/mqtt.md, "Security"); each command declares its own --broker.
#include <CLI/CLI.hpp>

#include "mqtt/broker.hpp"

namespace midas::cli {

void add_broker_login_flags(CLI::App& app, mqtt::BrokerLogin& login);

}  // namespace midas::cli
