#include "cli/broker_flags.hpp"

namespace midas::cli {

void add_broker_login_flags(CLI::App& app, mqtt::BrokerLogin& login) {
  app.add_option("--username", login.username, "User name for the broker");
  // From the environment too: a command line is seen by every local user in the process list.
  app.add_option("--password", login.password, "Password for the broker (or set MIDAS_BROKER_PASSWORD)")
      ->envname("MIDAS_BROKER_PASSWORD");
  app.add_option("--cafile", login.cafile, "TLS: the CA certificate (PEM) that signed the broker's");
  app.add_option("--certfile", login.certfile, "TLS: this client's certificate (PEM), for a broker that wants one");
  app.add_option("--keyfile", login.keyfile, "TLS: this client's private key (PEM, unencrypted)");
}

}  // namespace midas::cli
