#pragma once
// `midas component NAME`: simulated SAM components served over MQTT. A node hosts one component
// (base, arm, gripper, camera, display) or all five, on its own copy of the simulated world; each
// component has its own MQTT connection, so its availability and last will are its own.
//
//   midas::mqtt::ComponentNode node(world, {.broker = parse_broker_url(url), .components = {"base"}});
//   node.start();                  // connects; publishes <prefix>/base/availability "online"
//   ...                            // serves commands and clock ticks on libmosquitto's threads
//   node.stop();                   // "offline"
//
// The world: every node loads the same world file. The clock's first tick of a run carries the
// executor's whole world state; each later tick carries what the other components changed in
// the previous tick, and each answer carries what this node's components changed, so every copy
// stays equal to the executor's (docs/mqtt.md, "Simulated time and the world").
//
// Idempotence: a node remembers its answer to every request id of the current run and to the
// last tick, and sends that answer again when a command or tick comes again (after a reconnect)
// instead of executing it twice.
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "mqtt/broker.hpp"
#include "mqtt/protocol.hpp"
#include "robot/sim_components.hpp"
#include "world/world_model.hpp"

namespace midas::mqtt {

struct NodeOptions {
  BrokerOptions broker;
  std::string prefix = "midas";
  std::vector<std::string> components = {"base", "arm", "gripper", "camera", "display"};
  robot::SimTimings timings;
  robot::RobotDescription robot;  // the robot.yaml whose components it simulates (`components` name them)
  std::ostream* log = nullptr;  // one line per command executed or repeated, per run started
};

struct NodeStats {
  std::uint64_t commands_executed = 0;
  std::uint64_t commands_repeated = 0;  // answered again from memory, not executed
  std::uint64_t ticks = 0;
  std::uint64_t ticks_repeated = 0;
  std::uint64_t malformed = 0;          // payloads that did not decode, dropped
  std::uint64_t runs = 0;
};

class ComponentNode {
 public:
  // Throws InputError (field "component") for a component name the description lacks. `world` must outlive the node.
  ComponentNode(const world::World& world, NodeOptions options);
  ~ComponentNode();
  ComponentNode(const ComponentNode&) = delete;
  ComponentNode& operator=(const ComponentNode&) = delete;

  void start();
  void stop();
  // True once every component's connection is up.
  bool connected() const;
  // A failure that retrying will not mend (Client::fatal_error) on one of the connections: a
  // refused login, a failed TLS handshake. Empty if none.
  std::string fatal_error() const;
  NodeStats stats() const;
  // The request ids executed in the current run, in order (for tests: none twice).
  std::vector<std::uint64_t> executed() const;

 private:
  struct Hosted;
  void on_command(Hosted& h, const std::string& payload);
  void on_clock(const std::string& payload);
  void reset(std::uint64_t run);  // a new run: fresh world and components
  void say(const std::string& line);

  const world::World& world_;
  NodeOptions options_;
  Topics topics_;
  std::unique_ptr<world::RoutePlanner> routes_;
  mutable std::mutex mutex_;  // one lock for everything the network threads touch
  std::unique_ptr<robot::SimWorld> sim_;
  std::vector<std::unique_ptr<Hosted>> hosted_;  // in the robot's order: base, arm, gripper, camera, display
  std::uint64_t run_ = 0;
  std::uint64_t last_tick_ = 0;
  bool ticked_ = false;
  WorldState last_state_;  // this copy's state after the last tick
  NodeStats stats_;
  std::vector<std::uint64_t> executed_;
};

}  // namespace midas::mqtt
