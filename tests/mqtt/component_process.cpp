// A component process for the MQTT tests: `mqtt_test_component PORT PREFIX COMPONENT[,COMPONENT...] [LOG]`
// serves the named simulated components of the hallway world (hallway.hpp) on the broker at
// 127.0.0.1:PORT, as `midas component` does for a world file, until SIGTERM; it logs each command
// executed or repeated to LOG.
#include <csignal>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "../support/sam_robot.hpp"
#include "hallway.hpp"
#include "mqtt/component_node.hpp"

namespace {
volatile std::sig_atomic_t stop_requested = 0;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: mqtt_test_component PORT PREFIX COMPONENTS [LOG]\n";
    return 2;
  }
  std::signal(SIGTERM, [](int) { stop_requested = 1; });
  std::signal(SIGINT, [](int) { stop_requested = 1; });
  midas::world::World world = midas::mqtt::testing::hallway();
  midas::mqtt::NodeOptions options;
  options.robot = midas::testing::sam_robot();
  options.broker.port = std::stoi(argv[1]);
  options.prefix = argv[2];
  options.components.clear();
  std::stringstream names(argv[3]);
  for (std::string c; std::getline(names, c, ',');) options.components.push_back(c);
  std::ofstream log;
  if (argc > 4) {
    log.open(argv[4], std::ios::app);
    options.log = &log;
  }
  midas::mqtt::ComponentNode node(world, options);
  node.start();
  while (!stop_requested) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  node.stop();
  return 0;
}
