// `midas` without the network: serve and component are listed here and handed over whole to
// midas-net, as is `run --broker`; so `midas plan` and the others load no HTTP, MQTT or TLS library
// (issue 2; docs/cli.md, "Where the commands live"). midas-net is looked for next to this program
// (the build tree) and then in MIDAS_LIBEXEC_RELATIVE, relative to it (the installed layout).
#include <cerrno>
#include <climits>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/command.hpp"
#include "cli/network_commands.hpp"

namespace midas::cli {

namespace {

std::string own_directory() {
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error(std::string("cannot find this program's directory: ") + std::strerror(errno));
  std::string path(buf, static_cast<std::size_t>(n));
  return path.substr(0, path.rfind('/'));
}

// The places midas-net may be, in the order they are tried.
std::vector<std::string> network_program_candidates() {
  std::string dir = own_directory();
  return {dir + "/midas-net", dir + "/" MIDAS_LIBEXEC_RELATIVE "/midas-net"};
}

// A subcommand whose arguments all go to midas-net: no options of its own, not even --help, so
// that `midas serve --help` prints midas-net's help of serve.
Runner hand_over_all(CLI::App& app) {
  app.set_help_flag();
  app.prefix_command();
  return [] {
    hand_over_to_network_program();
    return int{kFailure};
  };
}

const Registrar serve{{"serve", network_commands::kServeSummary, hand_over_all, network_commands::kServeOrder}};
const Registrar component{
    {"component", network_commands::kComponentSummary, hand_over_all, network_commands::kComponentOrder}};

}  // namespace

void hand_over_to_network_program() {
  ProgramArgs args = program_args();
  std::vector<std::string> tried = network_program_candidates();
  for (const std::string& path : tried) {
    if (access(path.c_str(), X_OK) != 0) continue;
    execv(path.c_str(), args.argv);  // argv[0] stays: the usage lines say `midas`
    throw std::runtime_error("cannot run " + path + ": " + std::strerror(errno));
  }
  throw std::runtime_error("the network commands are carried out by midas-net, not found at " + tried[0] + " nor " +
                           tried[1]);
}

}  // namespace midas::cli

namespace midas::cli {

// `midas` links no MQTT: it hands `run --broker` over to midas-net before any mission starts.
std::shared_ptr<robot::RobotProvider> robot_behind_broker(const BrokerChoice&) {
  throw std::logic_error("midas: a mission with a broker is carried out by midas-net");
}

}  // namespace midas::cli
