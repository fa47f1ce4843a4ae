// `midas component NAME --broker mqtt://HOST:PORT`: one simulated component of the robot (base,
// arm, gripper, camera, display), several (base,arm) or all of them, served over MQTT as its own
// process until SIGINT or SIGTERM; `midas run --broker URL` then talks to it (docs/mqtt.md).
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/command.hpp"
#include "common/diagnostic.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/component_node.hpp"
#include "world/world_file.hpp"

namespace {

using namespace midas;

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_component_stop_signal(int) { g_stop = 1; }

struct Options {
  std::string name;
  std::string dir = "examples/sam";
  std::string broker;
  std::string username, password, cafile, certfile, keyfile;
  std::string prefix = "midas";
  bool quiet = false;
};

std::vector<std::string> component_list(const std::string& text) {
  if (text == "all") return {"base", "arm", "gripper", "camera", "display"};
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string c; std::getline(in, c, ',');) out.push_back(c);
  return out;
}

int run(const Options& o) {
  mqtt::NodeOptions no;
  no.broker = mqtt::parse_broker_url(o.broker);
  no.broker.username = o.username;
  no.broker.password = o.password;
  no.broker.cafile = o.cafile;
  no.broker.certfile = o.certfile;
  no.broker.keyfile = o.keyfile;
  if (o.certfile.empty() != o.keyfile.empty())
    throw InputError(Diagnostic{{o.certfile.empty() ? "--keyfile" : "--certfile", 0, 0},
                                "give both --certfile and --keyfile, or neither"});
  no.prefix = o.prefix;
  no.components = component_list(o.name);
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
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!warned && !node.connected() && std::chrono::steady_clock::now() - started > std::chrono::seconds(3)) {
      std::cerr << "midas component: waiting for the broker at " << mqtt::broker_text(no.broker) << "..." << std::endl;
      warned = true;
    }
  }
  node.stop();
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  mqtt::NodeStats s = node.stats();
  std::cout << "midas component " << o.name << ": stopped after " << s.runs << " runs, " << s.commands_executed
            << " commands executed, " << s.commands_repeated << " repeats answered from memory, " << s.ticks
            << " ticks" << std::endl;
  return cli::kOk;
}

const cli::Registrar reg{
    {"component", "Serve simulated robot components over MQTT, for `midas run --broker`",
     [](CLI::App& app) {
       auto o = std::make_shared<Options>();
       app.add_option("name", o->name, "base, arm, gripper, camera, display, a list (base,arm) or all")->required();
       app.add_option("--broker", o->broker, "The MQTT broker: mqtt://HOST:PORT or mqtts://HOST:PORT")->required();
       app.add_option("--robot", o->dir, "The robot's directory, whose world.yaml the components simulate (default examples/sam)");
       app.add_option("--username", o->username, "User name for the broker");
       app.add_option("--password", o->password, "Password for the broker");
       app.add_option("--cafile", o->cafile, "TLS: the CA certificate that signed the broker's");
       app.add_option("--certfile", o->certfile, "TLS: this client's certificate");
       app.add_option("--keyfile", o->keyfile, "TLS: this client's private key");
       app.add_option("--topic-prefix", o->prefix, "Root of the MQTT topics (default midas)");
       app.add_flag("-q,--quiet", o->quiet, "Do not print a line per command");
       return cli::Runner([o] { return run(*o); });
     },
     16}};

}  // namespace
