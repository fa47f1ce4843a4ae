#include "cli/broker_flags.hpp"

namespace midas::cli {

void add_broker_settings_flags(CLI::App& app, mqtt::BrokerSettings& settings) {
  app.add_option("--username", settings.username, "User name for the broker");
  // From the environment too: a command line is seen by every local user in the process list.
  app.add_option("--password", settings.password, "Password for the broker (or set MIDAS_BROKER_PASSWORD)")
      ->envname("MIDAS_BROKER_PASSWORD");
  app.add_option("--cafile", settings.cafile, "TLS: the CA certificate (PEM) that signed the broker's");
  app.add_option("--certfile", settings.certfile, "TLS: this client's certificate (PEM), for a broker that wants one");
  app.add_option("--keyfile", settings.keyfile, "TLS: this client's private key (PEM, unencrypted)");
  app.add_option("--mqtt-version", settings.mqtt_version, "MQTT protocol: 3.1.1 (the default) or 5");
}

}  // namespace midas::cli
