// `midas component NAME --broker mqtt://HOST:PORT`: one simulated component of the robot
// description (robot.yaml), several (base,arm) or all of them, served over MQTT as its own
// process until SIGINT or SIGTERM; `midas run --broker URL` then talks to it (docs/mqtt.md).
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/broker_flags.hpp"
#include "cli/command.hpp"
#include "cli/network_commands.hpp"
#include "common/diagnostic.hpp"
#include "common/files.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/component_node.hpp"
#include "robot/description.hpp"
#include "world/world_file.hpp"

namespace {

using namespace midas;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_component_stop_signal(int) { g_stop = 1; }

struct Options {
  std::string name;
  std::string dir;
  std::string broker;
  mqtt::BrokerSettings settings;
  std::string prefix = "midas";
  bool quiet = false;
};

// `all`: every component of the description that takes commands.
std::vector<std::string> component_list(const std::string& text, const robot::RobotDescription& robot) {
  std::vector<std::string> out;
  if (text == "all") {
    for (const robot::ComponentSpec& c : robot.components)
      if (!c.commands.empty()) out.push_back(c.name);
    return out;
  }
  std::stringstream in(text);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

int run(const Options& o) {
  mqtt::NodeOptions no;
  no.broker = mqtt::broker_options(o.broker, o.settings);
  no.prefix = o.prefix;
  std::string robot_file = o.dir + "/robot.yaml";
  no.robot = robot::read_robot_description(read_file(robot_file), robot_file);
  no.components = component_list(o.name, no.robot);
  if (!o.quiet) no.log = &std::cout;
  world::World world = world::load_world(o.dir + "/world.yaml");
  mqtt::ComponentNode node(world, no);

  auto old_int = std::signal(SIGINT, on_component_stop_signal);
  auto old_term = std::signal(SIGTERM, on_component_stop_signal);
  node.start();
  std::cout << "midas component " << o.name << ": serving on " << mqtt::broker_text(no.broker) << " under '"
            << o.prefix << "/'; stop with Ctrl-C" << std::endl;
  auto started = std::chrono::steady_clock::now();
  bool warned = false;
  std::string fatal;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    // A refused login or a failed TLS handshake: the connections have stopped trying.
    if (fatal = node.fatal_error(); !fatal.empty()) break;
    if (!warned && !node.connected() && std::chrono::steady_clock::now() - started > std::chrono::seconds(3)) {
      std::cerr << "midas component: waiting for the broker at " << mqtt::broker_text(no.broker) << "..." << std::endl;
      warned = true;
    }
  }
  node.stop();
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  if (!fatal.empty()) throw std::runtime_error(fatal);
  mqtt::NodeStats s = node.stats();
  std::cout << "midas component " << o.name << ": stopped after " << s.runs << " runs, " << s.commands_executed
            << " commands executed, " << s.commands_repeated << " repeats answered from memory, " << s.ticks
            << " ticks" << std::endl;
  return cli::kOk;
}

const cli::Registrar reg{
    {"component", cli::network_commands::kComponentSummary,
     [](CLI::App& app) {
       auto o = std::make_shared<Options>();
       app.add_option("name", o->name, "A component of the robot's robot.yaml, a list (base,arm) or all")->required();
       app.add_option("--broker", o->broker, "The MQTT broker: mqtt://HOST:PORT or mqtts://HOST:PORT")->required();
       app.add_option("--robot", o->dir, "The robot package's folder, whose components and home are simulated, e.g. examples/sam")
           ->required();
       cli::add_broker_settings_flags(app, o->settings);
       app.add_option("--topic-prefix", o->prefix, "Root of the MQTT topics (default midas)");
       app.add_flag("-q,--quiet", o->quiet, "Do not print a line per command");
       return cli::Runner([o] { return run(*o); });
     },
     cli::network_commands::kComponentOrder}};

}  // namespace
