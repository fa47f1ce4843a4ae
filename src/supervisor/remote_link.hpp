#pragma once
// The mission's robot when its components are served over MQTT (issue 8, docs/mqtt.md). Kept in a
// source file of its own so that a program without the network can leave libmosquitto (and
// OpenSSL) out: the `midas` command defines open_remote_link itself, so the linker takes no
// remote_link.o from this library, and `midas run --broker` is carried out by midas-net
// (docs/cli.md, "Where the commands live").
#include <memory>
#include <string>

#include "robot/command_port.hpp"
#include "supervisor/mission.hpp"

namespace midas::supervisor {

class RemoteLink {
 public:
  virtual ~RemoteLink() = default;
  virtual robot::CommandPort& port() = 0;
  virtual void publish_world() = 0;  // the components' world, for the engineer's view
  virtual bool link_lost() const = 0;
  virtual std::string link_error() const = 0;
};

// Connects to the components behind options.broker and waits until all are online; throws
// std::runtime_error naming the broker or the components missing.
std::unique_ptr<RemoteLink> open_remote_link(const world::World& world, const MissionOptions& options);

}  // namespace midas::supervisor
