#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>

#include "cli/command.hpp"
#include "common/diagnostic.hpp"
#include "common/files.hpp"

namespace midas::cli {

std::vector<CommandSpec>& commands() {
  static std::vector<CommandSpec> all;
  return all;
}

ProgramArgs& program_args() {
  static ProgramArgs args;
  return args;
}

void emit(const std::string& path, const std::string& text) {
  if (path.empty() || path == "-") {
    std::cout.flush();
    write_stdout(text);
  } else {
    write_file_atomically(path, text);
  }
}

}  // namespace midas::cli

int main(int argc, char** argv) {
  using namespace midas::cli;
  program_args() = {argc, argv};
  CLI::App app{"midas: an assistive robot that plans its own scenarios and runs them.\n"
               "Each subcommand has its own --help."};
  app.set_version_flag("--version", std::string("midas ") + MIDAS_VERSION);
  app.require_subcommand(1);
  auto& specs = commands();
  std::stable_sort(specs.begin(), specs.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  // When the first argument names a subcommand, only that one declares its options: declaring
  // every one's was most of `midas version`'s own time (issue 2). Otherwise (`midas --help`, a
  // mistyped name) all do, as `midas --help` shows some of their descriptions.
  std::string chosen = argc > 1 ? argv[1] : "";
  bool known = std::any_of(specs.begin(), specs.end(), [&](const auto& s) { return s.name == chosen; });
  std::map<CLI::App*, Runner> runners;
  for (auto& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.summary);
    if (!known || spec.name == chosen) runners[sub] = spec.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kInputError;
  }
  for (auto& [sub, run] : runners) {
    if (!sub->parsed()) continue;
    try {
      int status = run();
      // What a command printed is its answer: if it could not all be written (a full disk,
      // `> /dev/full`), the command failed.
      std::cout.flush();
      errno = 0;
      int err = std::fflush(stdout) != 0 ? errno : 0;
      if (err || std::ferror(stdout) || !std::cout) {
        std::cerr << "midas " << sub->get_name() << ": error: cannot write to standard output: "
                  << std::strerror(err ? err : EIO) << "\n";
        return status == kOk ? kFailure : status;
      }
      return status;
    } catch (const Exit& e) {
      return e.status;
    } catch (const midas::InputError& e) {
      std::cerr << e.what() << "\n";
      return kInputError;
    } catch (const std::exception& e) {
      std::cerr << "midas " << sub->get_name() << ": error: " << e.what() << "\n";
      return kFailure;
    }
  }
  return kInputError;
}
