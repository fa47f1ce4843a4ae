#pragma once
// Subcommands register themselves at static-initialisation time: a file cmd_<name>.cpp holds
//   static const midas::cli::Registrar reg{{"name", "one-line summary", setup}};
// where setup declares the subcommand's options on its CLI::App and returns the function that
// runs it and gives the exit status.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace midas::cli {

// Exit statuses shared by all subcommands.
enum ExitStatus : int {
  kOk = 0,
  kFailure = 1,       // the job ran and did not succeed (a plan that does not validate, ...)
  kInputError = 2,    // bad command line or bad input file
  kUnsolvable = 3,    // the planner proved that no plan exists
  kLimitReached = 4,  // time or memory limit reached before an answer
};

using Runner = std::function<int()>;

struct CommandSpec {
  std::string name;
  std::string summary;
  std::function<Runner(CLI::App&)> setup;
  int order = 100;  // position in `midas --help`
};

std::vector<CommandSpec>& commands();

struct Registrar {
  explicit Registrar(CommandSpec spec) { commands().push_back(std::move(spec)); }
};

// Thrown by a subcommand that has already told the user what went wrong: main exits with it.
struct Exit {
  int status;
};

// Writes `text` to `path` atomically, or to stdout when path is empty or "-".
void emit(const std::string& path, const std::string& text);

// The command line as main received it.
struct ProgramArgs {
  int argc = 0;
  char** argv = nullptr;
};
ProgramArgs& program_args();

// The network commands (serve, component, run --broker) live in midas-net, a program of their own,
// so that the others load no HTTP, MQTT or TLS library (docs/cli.md, "Where the commands live").
// In `midas` this replaces the process with midas-net, given the same arguments (it returns only
// by throwing); in midas-net it does nothing: the command runs there.
void hand_over_to_network_program();

}  // namespace midas::cli
