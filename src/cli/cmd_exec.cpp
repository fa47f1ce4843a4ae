// `midas exec SCENARIO.xml`: runs a scenario with the built-in handlers, printing one line per
// state entered and a summary. Exit status 0 when every agent reached a final state.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "common/diagnostic.hpp"
#include "common/files.hpp"
#include "exec/compiled.hpp"
#include "exec/executor.hpp"
#include "exec/progress_lines.hpp"
#include "exec/stubs.hpp"
#include "scenario/isen_xml.hpp"

namespace {

using namespace midas;

// The executor a SIGINT or SIGTERM asks to stop; request_stop only sets an atomic flag.
exec::Executor* g_running = nullptr;
extern "C" void on_stop_signal(int) {
  if (g_running) g_running->request_stop();
}

struct Options {
  std::string scenario;
  std::string trace;
  bool realtime = false;
  double tick_ms = 10;
  long long max_ticks = -1;  // -1: the default of the clock
  std::vector<std::string> events;
  bool list_handlers = false;
  bool stub_unknown = false;
};

// "Name" or "Name@250" (milliseconds after the start).
void schedule(exec::Executor& ex, const std::string& spec) {
  auto at = spec.rfind('@');
  std::string name = at == std::string::npos ? spec : spec.substr(0, at);
  double ms = 0;
  if (at != std::string::npos) {
    try {
      std::size_t used = 0;
      ms = std::stod(spec.substr(at + 1), &used);
      if (used != spec.size() - at - 1 || ms < 0) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw InputError(Diagnostic{{"--event", 0, 0}, "'" + spec + "' is not NAME or NAME@MILLISECONDS"});
    }
  }
  if (name.empty()) throw InputError(Diagnostic{{"--event", 0, 0}, "'" + spec + "' has no event name"});
  ex.schedule_event(name, std::chrono::duration_cast<exec::Duration>(std::chrono::duration<double, std::milli>(ms)));
}

int run(const Options& o) {
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  if (o.list_handlers) {
    for (const exec::HandlerSpec* h : handlers.all())
      std::cout << exec::signature_text(*h) << (h->summary.empty() ? "" : "\n    " + h->summary) << "\n";
    return cli::kOk;
  }
  if (o.scenario.empty()) {
    std::cerr << "midas exec: error: no scenario given (midas exec SCENARIO.xml)\n";
    return cli::kInputError;
  }
  if (!(o.tick_ms > 0) || o.tick_ms > 3.6e6) {
    std::cerr << "midas exec: error: --tick-ms must be a positive number of milliseconds (at most an hour)\n";
    return cli::kInputError;
  }
  FileText file(o.scenario);  // mapped, not copied: a plan's scenario may be tens of MB
  std::string_view text = file.text();
  exec::CompiledScenario compiled;
  try {
    scenario::Scenario sc = scenario::read_isen_xml(text, o.scenario);
    if (o.stub_unknown) {
      auto stubs = exec::add_stub_handlers(sc, handlers);
      if (!stubs.empty()) {
        std::cout << "stubs for " << stubs.size() << " unknown handlers:";
        for (const auto& n : stubs) std::cout << ' ' << n;
        std::cout << '\n';
      }
    }
    compiled = exec::compile(sc, handlers);
  } catch (const InputError& e) {
    std::cerr << e.format(text) << "\n";
    return cli::kInputError;
  }

  exec::ProgressLines progress(std::cout, o.realtime);  // an observer beside the trace
  exec::ExecOptions options;
  options.clock = o.realtime ? exec::ClockKind::RealTime : exec::ClockKind::Simulated;
  options.tick_period = std::chrono::duration_cast<exec::Duration>(std::chrono::duration<double, std::milli>(o.tick_ms));
  // A simulated run waiting for an event nobody sends would spin forever: a million ticks by default.
  options.max_ticks = o.max_ticks >= 0 ? static_cast<std::uint64_t>(o.max_ticks) : (o.realtime ? 0 : 1000000);
  options.trace_path = o.trace;
  options.observers = {&progress};
  exec::Executor executor(compiled, options);
  for (const auto& e : o.events) schedule(executor, e);

  g_running = &executor;
  auto old_int = std::signal(SIGINT, on_stop_signal);
  auto old_term = std::signal(SIGTERM, on_stop_signal);
  auto wall_start = std::chrono::steady_clock::now();
  exec::RunResult r = executor.run();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  g_running = nullptr;

  std::printf("run ended (%s) at tick %llu, %.3f s %s (%.3f s of wall time): %llu transitions, %llu handler calls, "
              "%llu events\n",
              std::string(exec::reason_name(r.reason)).c_str(), static_cast<unsigned long long>(r.ticks),
              std::chrono::duration<double>(r.time).count(), o.realtime ? "of real time" : "simulated", wall,
              static_cast<unsigned long long>(r.transitions), static_cast<unsigned long long>(r.calls),
              static_cast<unsigned long long>(r.events));
  for (const auto& a : r.agents) {
    std::cout << "  " << a.name << ": " << exec::status_name(a.status) << " in state " << a.state << " at tick "
              << a.tick;
    if (!a.error.empty()) std::cout << ": " << a.error;
    std::cout << "\n";
  }
  std::cout << (r.all_final() ? "every agent reached a final state\n" : "not every agent reached a final state\n");
  std::cout.flush();
  if (!r.trace_error.empty()) {
    std::cerr << "midas exec: error: " << r.trace_error << "\n";
    return cli::kFailure;
  }
  return r.all_final() ? cli::kOk : cli::kFailure;
}

const cli::Registrar reg{{"exec", "Run a scenario (ISEN XML) with the built-in handlers",
                          [](CLI::App& app) {
                            auto o = std::make_shared<Options>();
                            app.add_option("scenario", o->scenario, "The scenario, an ISEN XML file");
                            app.add_option("--trace", o->trace, "Write a JSON Lines trace of the run to FILE");
                            app.add_flag("--realtime", o->realtime,
                                         "Tick on the wall clock instead of the simulated one");
                            app.add_option("--tick-ms", o->tick_ms, "Tick period in milliseconds (default 10)");
                            app.add_option("--max-ticks", o->max_ticks,
                                           "Stop after N ticks; 0: never (default: 1000000 simulated, 0 real time)")
                                ->check(CLI::NonNegativeNumber);
                            app.add_option("--event", o->events,
                                           "Post external event NAME at MS milliseconds (NAME@MS, or NAME for 0); "
                                           "repeatable");
                            app.add_flag("--handlers", o->list_handlers, "List the built-in handlers and exit");
                            app.add_flag("--stub-unknown", o->stub_unknown,
                                         "Run unknown handlers as stubs that log their call (as conditions they never hold)");
                            return cli::Runner([o] { return run(*o); });
                          },
                          40}};

}  // namespace
