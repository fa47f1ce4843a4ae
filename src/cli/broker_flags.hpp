#pragma once
// The flags that say how to talk to the MQTT broker (login, TLS files, protocol version), the
// same for `midas run` and `midas component` (docs/mqtt.md); each command declares its own --broker.
#include <CLI/CLI.hpp>

#include "mqtt/broker.hpp"

namespace midas::cli {

void add_broker_settings_flags(CLI::App& app, mqtt::BrokerSettings& settings);

}  // namespace midas::cli
