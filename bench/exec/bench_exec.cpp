// The executor's figures, as a table: loading a 100,000-state chain from ISEN XML, running it
// (transitions per second), and the latency from an external event to its handler in real time.
//
//   build/bench/exec/bench_exec [STATES] [RUNS]      (defaults: 100000 states, 5 runs)
//
// The first load in a process is the one a user waits for (`midas exec big.xml`), and it costs
// more than later ones, which reuse the memory the previous load freed: the bench times it in
// RUNS fresh processes, re-executing itself as `bench_exec --load-once FILE`, besides the loads
// repeated in this process.
// Each state of the chain has one ON_ENTRY handler reading one INTEGER argument, and leaves on
// the condition True() for the next; the last is final. Figures are medians of RUNS runs.
// Built with BehaviorTree.CPP 4.10 found by CMake (bench/exec/CMakeLists.txt), the bench also times
// its load of a tree of as many action nodes, each with one integer port, in fresh processes
// alternating with midas's, and the target column is half of that CPU time.
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "common/files.hpp"
#include "exec/compiled.hpp"
#include "exec/executor.hpp"
#include "scenario/isen_xml.hpp"
#include "../timing.hpp"

namespace {

using namespace midas;
using bench::cpu_seconds;
using bench::median;
using bench::percentile;
using bench::seconds_since;
using Clock = std::chrono::steady_clock;

std::string chain_xml(int states) {
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Model_Xml xmlns=\"http://www.Root.com/schema\">\n"
                    "<IsenPropertiesSet xmlns=\"\" name=\"chain\">\n<sequence name=\"Chain\">\n";
  for (int i = 0; i < states; ++i) {
    const char* type = i == 0 ? "INITIAL_STATE" : i + 1 == states ? "FINAL_STATE" : "NORMAL_STATE";
    xml += "<state name=\"s" + std::to_string(i) + "\" type=\"" + type + "\">\n  <on_entry><action>Work(n=" +
           std::to_string(i) + ")</action></on_entry>\n";
    if (i + 1 < states)
      xml += "  <on_condition><condition>True()</condition><transition next_state=\"s" + std::to_string(i + 1) +
             "\"/></on_condition>\n";
    xml += "</state>\n";
  }
  xml += "</sequence>\n<agent name=\"Runner\" start_sequence=\"Chain\" start_priority=\"1\"/>\n"
         "</IsenPropertiesSet>\n</Model_Xml>\n";
  return xml;
}

// The same shape for BehaviorTree.CPP (bench_btcpp_load): a sequence of as many action nodes, each
// with one integer input port.
std::string tree_xml(int nodes) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">\n<BehaviorTree ID=\"Main\">\n<Sequence>\n";
  for (int i = 0; i < nodes; ++i) xml += "  <Work n=\"" + std::to_string(i) + "\"/>\n";
  xml += "</Sequence>\n</BehaviorTree>\n</root>\n";
  return xml;
}

std::atomic<std::int64_t> g_sink{0};

exec::HandlerRegistry chain_handlers() {
  exec::HandlerRegistry r = exec::HandlerRegistry::with_builtins();
  r.add("Work", {"n"}, [](std::int64_t n) { g_sink.fetch_add(n, std::memory_order_relaxed); });
  return r;
}

long minor_faults() {
  rusage r{};
  ::getrusage(RUSAGE_SELF, &r);
  return r.ru_minflt;
}

// One load, as `midas exec` does it, in a process that loaded nothing before: prints the wall
// and CPU seconds of read + check + compile, the CPU seconds of each part and the page faults.
int load_once(const std::string& path) {
  exec::HandlerRegistry handlers = chain_handlers();
  long f0 = minor_faults();
  auto t0 = Clock::now();
  double c0 = cpu_seconds();
  FileText file(path);  // as `midas exec` reads it
  scenario::Scenario sc = scenario::read_isen_xml(file.text(), path);
  double c1 = cpu_seconds();
  exec::CompiledScenario compiled = exec::compile(sc, handlers);
  double c2 = cpu_seconds();
  double wall = seconds_since(t0);
  std::printf("%.6f %.6f %.6f %.6f %ld\n", wall, c2 - c0, c1 - c0, c2 - c1, minor_faults() - f0);
  return compiled.sequences.empty() ? 1 : 0;
}

struct FreshLoad {
  double wall = 0, cpu = 0, read_cpu = 0, compile_cpu = 0, faults = 0;
  double process_cpu = 0;  // the child's whole CPU time: start, load, freeing, exit
};

// Runs `program [--load-once] path` and returns what it prints; `usage` gets its resources.
std::string run_child(const std::string& program, bool load_once_flag, const std::string& path, rusage& usage) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    ::close(fds[1]);
    if (load_once_flag)
      ::execl(program.c_str(), program.c_str(), "--load-once", path.c_str(), static_cast<char*>(nullptr));
    else
      ::execl(program.c_str(), program.c_str(), path.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string out;
  char buf[256];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(program + " failed: " + out);
  return out;
}

// Runs `self --load-once path` and reads the figures it prints.
FreshLoad fresh_load(const std::string& self, const std::string& path) {
  rusage usage{};
  std::string out = run_child(self, true, path, usage);
  FreshLoad f;
  if (std::sscanf(out.c_str(), "%lf %lf %lf %lf %lf", &f.wall, &f.cpu, &f.read_cpu, &f.compile_cpu, &f.faults) != 5)
    throw std::runtime_error("bench_exec --load-once failed: " + out);
  f.process_cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                  static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  return f;
}

// BehaviorTree.CPP's load of the same size in a fresh process: wall, CPU, page faults.
FreshLoad btcpp_load([[maybe_unused]] const std::string& path) {
  FreshLoad f;
#ifdef MIDAS_BTCPP_LOAD
  rusage usage{};
  std::string out = run_child(MIDAS_BTCPP_LOAD, false, path, usage);
  if (std::sscanf(out.c_str(), "%lf %lf %lf", &f.wall, &f.cpu, &f.faults) != 3)
    throw std::runtime_error("bench_btcpp_load failed: " + out);
#endif
  return f;
}

struct Latency {
  double median_us = 0, p99_us = 0;
};

// One real-time run: a poster thread sends `samples` events at random moments; the handler of
// the event's trigger measures how long after the post it runs.
Latency event_latency(std::chrono::milliseconds tick, bool wake_on_event, int samples) {
  std::atomic<std::int64_t> posted_at{0};
  std::atomic<int> handled{0};
  std::vector<double> latencies;
  latencies.reserve(static_cast<std::size_t>(samples));
  exec::HandlerRegistry r = exec::HandlerRegistry::with_builtins();
  r.add("Stamp", {}, [&] {
    auto now = Clock::now().time_since_epoch().count();
    latencies.push_back(static_cast<double>(now - posted_at.load()) / 1e3);
    handled.fetch_add(1);
  });
  scenario::Scenario s;
  scenario::Sequence seq;
  seq.name = "Main";
  scenario::State wait;
  wait.name = "Wait";
  wait.kind = scenario::StateKind::Initial;
  scenario::Trigger on_ping;
  on_ping.kind = scenario::Trigger::Kind::Event;
  on_ping.event = "Ping";
  scenario::HandlerCall stamp;
  stamp.handler = "Stamp";
  on_ping.actions.push_back(stamp);
  wait.triggers.push_back(on_ping);
  seq.states.push_back(wait);
  s.sequences.push_back(seq);
  s.agents.push_back({"Listener", "Main", 1, {}});
  auto compiled = exec::compile(s, r);
  exec::ExecOptions options;
  options.clock = exec::ClockKind::RealTime;
  options.tick_period = tick;
  options.wake_on_event = wake_on_event;
  exec::Executor ex(compiled, options);
  std::thread poster([&] {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> pause_us(0, static_cast<int>(tick.count()) * 1000);
    for (int i = 0; i < samples; ++i) {
      std::this_thread::sleep_for(std::chrono::microseconds(200 + pause_us(rng)));
      posted_at.store(Clock::now().time_since_epoch().count());
      ex.post_event("Ping");
      while (handled.load() <= i) std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    ex.request_stop();
  });
  ex.run();
  poster.join();
  return {median(latencies), percentile(latencies, 0.99)};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--load-once") return load_once(argv[2]);
  int states = argc > 1 ? std::atoi(argv[1]) : 100000;
  int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  if (states < 2 || runs < 1) {
    std::fprintf(stderr, "usage: bench_exec [STATES>=2] [RUNS>=1]\n");
    return 2;
  }
  std::string path = (std::filesystem::temp_directory_path() / ("midas-bench-chain-" + std::to_string(::getpid()) + ".xml")).string();
  std::string trace_path = path + ".trace.jsonl";
  write_file_atomically(path, chain_xml(states));
  exec::HandlerRegistry handlers = chain_handlers();

  // The first load in fresh processes, before this one has loaded anything, alternating with
  // BehaviorTree.CPP's load of a tree as large when the bench was built with it.
#ifdef MIDAS_BTCPP_LOAD
  const bool with_btcpp = true;
#else
  const bool with_btcpp = false;
#endif
  std::string tree_path = path + ".tree.xml";
  if (with_btcpp) write_file_atomically(tree_path, tree_xml(states));
  std::vector<FreshLoad> fresh, reference;
  for (int i = 0; i < runs; ++i) {
    fresh.push_back(fresh_load("/proc/self/exe", path));
    if (with_btcpp) reference.push_back(btcpp_load(tree_path));
  }
  if (with_btcpp) std::filesystem::remove(tree_path);
  auto median_of = [&](const std::vector<FreshLoad>& loads, double FreshLoad::*field) {
    std::vector<double> v;
    for (const auto& f : loads) v.push_back(f.*field);
    return median(v);
  };
  auto fresh_median = [&](double FreshLoad::*field) { return median_of(fresh, field); };

  // Wall time and CPU time of this process: on a shared machine the CPU time is the steadier.
  std::vector<double> read_s, compile_s, load_s, read_cpu, compile_cpu, load_cpu, run_rate, run_rate_cpu, trace_rate, trace_rate_cpu;
  std::uint64_t transitions = 0;
  for (int i = 0; i < runs; ++i) {
    auto t0 = Clock::now();
    double c0 = cpu_seconds();
    FileText file(path);
    scenario::Scenario sc = scenario::read_isen_xml(file.text(), path);
    double read = seconds_since(t0), read_c = cpu_seconds() - c0;
    auto t1 = Clock::now();
    double c1 = cpu_seconds();
    exec::CompiledScenario compiled = exec::compile(sc, handlers);
    double comp = seconds_since(t1), comp_c = cpu_seconds() - c1;
    read_s.push_back(read);
    compile_s.push_back(comp);
    load_s.push_back(read + comp);
    read_cpu.push_back(read_c);
    compile_cpu.push_back(comp_c);
    load_cpu.push_back(read_c + comp_c);

    exec::Executor ex(compiled);
    auto t2 = Clock::now();
    double c2 = cpu_seconds();
    exec::RunResult r = ex.run();
    double run = seconds_since(t2), run_c = cpu_seconds() - c2;
    if (!r.all_final() || r.transitions != static_cast<std::uint64_t>(states - 1)) {
      std::fprintf(stderr, "bench_exec: the chain did not run to its end\n");
      return 1;
    }
    transitions = r.transitions;
    run_rate.push_back(static_cast<double>(r.transitions) / run);
    run_rate_cpu.push_back(static_cast<double>(r.transitions) / run_c);

    exec::ExecOptions traced;
    traced.trace_path = trace_path;
    exec::Executor ex2(compiled, traced);
    auto t3 = Clock::now();
    double c3 = cpu_seconds();
    ex2.run();
    trace_rate.push_back(static_cast<double>(r.transitions) / seconds_since(t3));
    trace_rate_cpu.push_back(static_cast<double>(r.transitions) / (cpu_seconds() - c3));
  }
  auto trace_bytes = std::filesystem::file_size(trace_path);
  std::filesystem::remove(path);
  std::filesystem::remove(trace_path);

  struct LatencyRow {
    const char* config;
    std::chrono::milliseconds tick;
    bool wake;
  };
  const LatencyRow latency_rows[] = {{"10 ms tick, wake on event", std::chrono::milliseconds(10), true},
                                     {"10 ms tick, no wake", std::chrono::milliseconds(10), false},
                                     {"1 ms tick, no wake", std::chrono::milliseconds(1), false}};
  std::vector<std::pair<double, double>> latency;
  const int latency_runs = std::min(runs, 3);
  for (const auto& row : latency_rows) {
    std::vector<double> medians, p99s;
    for (int i = 0; i < latency_runs; ++i) {
      Latency l = event_latency(row.tick, row.wake, 200);
      medians.push_back(l.median_us);
      p99s.push_back(l.p99_us);
    }
    latency.emplace_back(median(medians), median(p99s));
  }

  std::printf("midas exec benchmark: chain of %d states, one ON_ENTRY handler reading one INTEGER each,\n"
              "leaving on True(); medians of %d runs (latency: %d runs of 200 events)\n\n",
              states, runs, latency_runs);
  auto row = [](const std::string& measure, const std::string& wall, const std::string& cpu, const char* ref,
                const char* target) {
    std::printf("| %-62s | %12s | %12s | %12s | %9s |\n", measure.c_str(), wall.c_str(), cpu.c_str(), ref, target);
  };
  auto fmt = [](const char* f, double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, f, v);
    return std::string(buf);
  };
  row("measure", "wall", "CPU", "BT.CPP 4.10", "target");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(64, '-').c_str(), std::string(14, '-').c_str(),
              std::string(14, '-').c_str(), std::string(14, '-').c_str(), std::string(11, '-').c_str());
  // The target: at most half of BehaviorTree.CPP's CPU time for a tree as large, measured here.
  std::string ref_cpu = with_btcpp ? fmt("%.3f s", median_of(reference, &FreshLoad::cpu)) : "not built";
  std::string target = with_btcpp ? "<= " + fmt("%.3f s", median_of(reference, &FreshLoad::cpu) / 2) : "<= half";
  row("first load in a fresh process: read, parse, check, compile", fmt("%.3f s", fresh_median(&FreshLoad::wall)),
      fmt("%.3f s", fresh_median(&FreshLoad::cpu)), ref_cpu.c_str(), target.c_str());
  row("  of which ISEN XML read and model check (src/scenario)", "", fmt("%.3f s", fresh_median(&FreshLoad::read_cpu)),
      "", "");
  row("  of which check and compile against the registry (src/exec)", "",
      fmt("%.3f s", fresh_median(&FreshLoad::compile_cpu)), "", "");
  std::string ref_faults = with_btcpp ? fmt("%.0f", median_of(reference, &FreshLoad::faults)) : "";
  row("  page faults during the load", "", fmt("%.0f", fresh_median(&FreshLoad::faults)), ref_faults.c_str(), "");
  if (with_btcpp)
    row("  BehaviorTree.CPP's load, wall", "", "", fmt("%.3f s", median_of(reference, &FreshLoad::wall)).c_str(), "");
  row("  the whole fresh process (start, load, free, exit)", "", fmt("%.3f s", fresh_median(&FreshLoad::process_cpu)),
      "", "");
  row("load again in the same process: read, parse, check, compile", fmt("%.3f s", median(load_s)),
      fmt("%.3f s", median(load_cpu)), "", "");
  row("  of which ISEN XML read and model check (src/scenario)", fmt("%.3f s", median(read_s)),
      fmt("%.3f s", median(read_cpu)), "", "");
  row("  of which check and compile against the registry (src/exec)", fmt("%.3f s", median(compile_s)),
      fmt("%.3f s", median(compile_cpu)), "", "");
  row("transitions per second, trace off", fmt("%.2f M/s", median(run_rate) / 1e6),
      fmt("%.2f M/s", median(run_rate_cpu) / 1e6), "2.0 M/s", ">= 4 M/s");
  row("transitions per second, JSON Lines trace on (" + fmt("%.0f", static_cast<double>(trace_bytes) / 1e6) + " MB)",
      fmt("%.2f M/s", median(trace_rate) / 1e6), fmt("%.2f M/s", median(trace_rate_cpu) / 1e6), "", "");
  for (std::size_t i = 0; i < latency.size(); ++i) {
    row(std::string("event-to-handler latency, ") + latency_rows[i].config + ": median",
        fmt("%.1f us", latency[i].first), "", "", "");
    row(std::string("event-to-handler latency, ") + latency_rows[i].config + ": p99",
        fmt("%.1f us", latency[i].second), "", "", "");
  }
  std::printf("\n(%llu transitions per run; handler checksum %lld)\n", static_cast<unsigned long long>(transitions),
              static_cast<long long>(g_sink.load()));
  return 0;
}
