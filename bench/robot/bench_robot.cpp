// The simulated robot's figures, as a table: the Table 2 plan carried out by the executor with
// the simulated SAM robot in the tests' corridor world (10 ms ticks), without and with each
// fault; simulated time, ticks, wall time and CPU time per tick (the executor's step and the
// robot's advance together). Medians of RUNS runs.
//
//   build/bench/robot/bench_robot [RUNS]      (default 5)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "../../tests/robot/scenario_run.hpp"

namespace {

using namespace midas;
using Clock = std::chrono::steady_clock;

double cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) / 1e9;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  plan::Plan plan = robot::testing::table2_plan();
  const std::vector<std::string> cases = {"", "door-closed=hall@50.5", "arm-fails", "object-missing=migralgine",
                                          "silent=camera", "emergency-stop@6"};
  std::printf("%-28s %-12s %10s %8s %10s %10s %12s\n", "fault", "end", "simulated", "ticks", "wall ms", "cpu ms",
              "us per tick");
  for (const std::string& fault : cases) {
    std::vector<double> wall, cpu;
    std::string end;
    double simulated = 0;
    std::uint64_t ticks = 0;
    for (int i = 0; i < runs; ++i) {
      std::vector<std::string> faults;
      if (!fault.empty()) faults.push_back(fault);
      robot::testing::ScenarioRun run(plan, faults);
      auto t0 = Clock::now();
      double c0 = cpu_seconds();
      exec::RunResult r = run.run();
      cpu.push_back((cpu_seconds() - c0) * 1e3);
      wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      end = r.agents.empty() ? "" : r.agents.front().state;
      simulated = std::chrono::duration<double>(r.time).count();
      ticks = r.ticks;
    }
    std::printf("%-28s %-12s %9.2fs %8llu %10.2f %10.2f %12.3f\n", fault.empty() ? "(none)" : fault.c_str(),
                end.c_str(), simulated, static_cast<unsigned long long>(ticks), median(wall), median(cpu),
                median(cpu) * 1e3 / static_cast<double>(ticks ? ticks : 1));
  }
  return 0;
}
