#pragma once
// The server's API over real HTTP on an ephemeral loopback port, with the mission double behind
// it: what the server tests start, and the requests they send most.
#include <httplib.h>

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "mission_double.hpp"
#include "server/server.hpp"

namespace midas::server::testing {

struct Running {
  explicit Running(double speed, ServerOptions options = {}) : mission(speed) {
    options.host = "127.0.0.1";
    options.port = 0;
    server = std::make_unique<Server>(mission, options);
    port = server->start();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(30, 0);
    return c;
  }
  doubles::MissionDouble mission;
  std::unique_ptr<Server> server;
  int port = 0;
};

inline nlohmann::json body_of(const httplib::Result& r) { return nlohmann::json::parse(r->body); }

inline httplib::Result submit(httplib::Client& c, const std::string& goal) {
  return c.Post("/api/missions", nlohmann::json{{"goal", goal}}.dump(), "application/json");
}

}  // namespace midas::server::testing
