// `midas serve [ROBOT_DIR]`: the web page for the person and the engineer, and its JSON API
// (docs/web.md). Runs until SIGINT or SIGTERM.
#include <csignal>
#include <iostream>
#include <pthread.h>
#include <thread>

#include "cli/command.hpp"
#include "cli/network_commands.hpp"
#include "robot/sim_link.hpp"
#include "server/server.hpp"

namespace {

struct ServeArgs {
  std::string robot_dir = ".";
  midas::server::ServerOptions server;
  double speed = 1;
  std::string trace;
  std::vector<std::string> faults;
  double planner_time_limit_s = 30;
};

// SIGINT and SIGTERM are taken by a thread of their own (sigwait), which stops the server.
int serve(const ServeArgs& args) {
  midas::supervisor::MissionOptions options;
  options.realtime = true;  // the person watches the robot at its own speed
  options.time_scale = args.speed;
  options.trace_path = args.trace;
  options.faults = args.faults;
  options.planner_time_limit_s = args.planner_time_limit_s;
  options.robot = midas::robot::simulated_robot();
  // Requests given while the robot is busy wait here (docs/web.md, "Requests while busy").
  options.queue = std::make_shared<midas::supervisor::RequestQueue>(args.server.queue_capacity);
  auto backend = midas::server::make_mission_backend(args.robot_dir, options);

  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);  // before any thread starts: all inherit it

  midas::server::Server server(*backend, args.server);
  int port = 0;
  try {
    port = server.bind();
  } catch (const std::exception& e) {
    std::cerr << "midas serve: " << e.what() << "\n";
    return midas::cli::kFailure;
  }
  std::string url = "http://" + (args.server.host.find(':') != std::string::npos ? "[" + args.server.host + "]"
                                                                                  : args.server.host) +
                    ":" + std::to_string(port) + "/";
  if (!server.token().empty()) url += "?token=" + server.token();
  std::cout << "midas serve: " << url << std::endl;
  if (!server.token().empty()) std::cout << "midas serve: token " << server.token() << std::endl;

  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    server.stop();
  });
  server.serve();
  server.stop();
  pthread_kill(waiter.native_handle(), SIGTERM);  // wakes the waiter if serve() ended otherwise
  waiter.join();
  return midas::cli::kOk;
}

const midas::cli::Registrar reg{{"serve", midas::cli::network_commands::kServeSummary,
                                 [](CLI::App& app) {
                                   auto args = std::make_shared<ServeArgs>();
                                   app.add_option("robot_dir", args->robot_dir,
                                                  "Directory with domain.pddl, handlers.yaml and world.yaml")
                                       ->capture_default_str();
                                   app.add_option("--host", args->server.host, "Address to listen on")
                                       ->capture_default_str();
                                   app.add_option("--port", args->server.port, "Port (0: any free one)")
                                       ->capture_default_str()
                                       ->check(CLI::Range(0, 65535));
                                   app.add_option("--token", args->server.token,
                                                  "Token every request must carry (made up when the host is not "
                                                  "loopback and none is given)");
                                   app.add_option("--speed", args->speed, "Run N times faster than real time")
                                       ->capture_default_str()
                                       ->check(CLI::Range(0.01, 10000.0));
                                   app.add_option("--trace", args->trace, "Write each mission's trace (JSON Lines) here");
                                   app.add_option("--fault", args->faults, "Inject a fault: NAME[=ARG][@SECONDS]");
                                   app.add_option("--queue", args->server.queue_capacity,
                                                  "Requests that may wait while the robot is busy (0: refuse them, 409)")
                                       ->capture_default_str()
                                       ->check(CLI::Range(0, 100));
                                   app.add_option("--planner-time-limit", args->planner_time_limit_s,
                                                  "Seconds per planning")
                                       ->capture_default_str();
                                   return midas::cli::Runner([args] { return serve(*args); });
                                 },
                                 midas::cli::network_commands::kServeOrder}};

}  // namespace
