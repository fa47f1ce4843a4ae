// The server with the mission double behind it: `serve_double [PORT] [SPEED]`. Prints the
// address as `midas serve` does and serves until SIGINT or SIGTERM. For the browser tests when
// no real mission is built, and for trying the page without a robot.
#include <csignal>
#include <iostream>
#include <pthread.h>
#include <string>
#include <thread>

#include "mission_double.hpp"
#include "server/server.hpp"

int main(int argc, char** argv) {
  const int port = argc > 1 ? std::stoi(argv[1]) : 0;
  const double speed = argc > 2 ? std::stod(argv[2]) : 1.0;
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  midas::server::doubles::MissionDouble mission(speed);
  midas::server::ServerOptions options;
  options.port = port;
  midas::server::Server server(mission, options);
  std::cout << "midas serve: http://127.0.0.1:" << server.bind() << "/" << std::endl;
  std::thread waiter([&] {
    int sig = 0;
    sigwait(&signals, &sig);
    server.stop();
  });
  server.serve();
  server.stop();
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
}
