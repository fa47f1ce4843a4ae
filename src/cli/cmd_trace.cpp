// `midas trace FILE`: prints a JSON Lines trace written by `midas exec --trace` for a person.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "common/diagnostic.hpp"
#include "common/files.hpp"
#include "exec/trace_reader.hpp"

namespace {

using namespace midas;

struct Options {
  std::string file;
  std::string agent;
  std::vector<std::string> kinds;
};

int run(const Options& o) {
  std::string text = read_file(o.file);
  exec::Trace trace;
  try {
    trace = exec::read_trace(text, o.file);
  } catch (const InputError& e) {
    std::cerr << e.format(text) << "\n";
    return cli::kInputError;
  }
  for (const exec::TraceLine& line : trace.lines) {
    if (!o.agent.empty() && line.text("agent") != o.agent) continue;
    if (!o.kinds.empty() && std::find(o.kinds.begin(), o.kinds.end(), line.kind) == o.kinds.end()) continue;
    std::cout << exec::format_trace_line(line) << '\n';
  }
  if (trace.truncated)
    std::cout << "(the last line is cut short: the run was interrupted while writing it)\n";
  return cli::kOk;
}

const cli::Registrar reg{{"trace", "Print a trace written by `midas exec --trace` readably",
                          [](CLI::App& app) {
                            auto o = std::make_shared<Options>();
                            app.add_option("file", o->file, "The JSON Lines trace")->required();
                            app.add_option("--agent", o->agent, "Only the lines of this agent");
                            app.add_option("--kind", o->kinds,
                                           "Only lines of this kind (transition, call, event, trigger, set, display, "
                                           "log, error, agent_end, run_start, run_end); repeatable");
                            return cli::Runner([o] { return run(*o); });
                          },
                          41}};

}  // namespace
