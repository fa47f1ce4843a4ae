#pragma once
// Where the broker is and how to log in: `--broker mqtt://host:port` (or mqtts:// for TLS), with
// `--username`, `--password`, `--cafile`, `--certfile`, `--keyfile` for a broker that needs them.
#include <string>
#include <string_view>

namespace midas::mqtt {

struct BrokerOptions {
  std::string host = "127.0.0.1";
  int port = 1883;
  bool tls = false;          // mqtts:// or a CA file given
  std::string username;      // empty: anonymous
  std::string password;
  std::string cafile;        // TLS: the CA that signed the broker's certificate
  std::string capath;        // TLS: a directory of CA certificates (default: the system's, for mqtts://)
  std::string certfile;      // TLS client certificate (both or neither of cert and key)
  std::string keyfile;
  int keepalive_s = 10;      // the broker sends a dead client's last will after 1.5 times this
  // Seconds between reconnection attempts after the broker went away.
  unsigned reconnect_delay_s = 1;
};

// Parses "mqtt://host[:port]" (port 1883) or "mqtts://host[:port]" (port 8883; TLS). Throws
// InputError at `field` (e.g. "--broker") saying what is wrong.
BrokerOptions parse_broker_url(std::string_view url, std::string_view field = "--broker");

// "mqtt://127.0.0.1:1883", for messages.
std::string broker_text(const BrokerOptions& b);

}  // namespace midas::mqtt
