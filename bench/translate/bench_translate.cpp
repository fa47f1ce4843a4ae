// Times the scenario stage on a long plan: translating a 1,000-action SAM plan with the SAM
// handler library, writing its ISEN XML, and reading that XML back (with every check). Prints one
// row per step: the median, fastest and slowest wall time of several runs, and the median CPU
// time of this thread (less disturbed by other processes on a shared machine).
//   usage: bench_translate [ACTIONS] [RUNS]      (defaults 1000 and 21)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// The seed's Table 2 plan repeated, each repetition with its own objects, so that every state
// has a distinct ground name as in a real long plan.
midas::plan::Plan long_plan(const midas::plan::Plan& base, std::size_t actions) {
  midas::plan::Plan plan;
  for (std::size_t i = 0; plan.steps.size() < actions; ++i) {
    midas::plan::PlanStep step = base.steps[i % base.steps.size()];
    for (auto& a : step.args) a.append(1, '-').append(std::to_string(i / base.steps.size()));
    plan.steps.push_back(std::move(step));
  }
  midas::plan::schedule_sequentially(plan);
  return plan;
}

struct Row {
  std::string name;
  std::vector<double> ms, cpu_ms;
};

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

Row time(const std::string& name, int runs, const std::function<void()>& job) {
  Row row{name, {}, {}};
  job();  // warm up caches and the allocator
  for (int r = 0; r < runs; ++r) {
    double cpu = thread_cpu_ms();
    auto start = Clock::now();
    job();
    row.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    row.cpu_ms.push_back(thread_cpu_ms() - cpu);
  }
  std::sort(row.ms.begin(), row.ms.end());
  std::sort(row.cpu_ms.begin(), row.cpu_ms.end());
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t actions = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000;
  int runs = argc > 2 ? std::atoi(argv[2]) : 21;
  if (actions == 0 || runs <= 0) {
    std::fprintf(stderr, "usage: bench_translate [ACTIONS] [RUNS]\n");
    return 2;
  }
  const std::string sam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";
  std::string library_text = midas::read_file(sam + "handlers.yaml");
  auto library = midas::translate::read_handler_library(library_text, "handlers.yaml");
  auto plan = long_plan(midas::plan::read_plan(midas::read_file(sam + "plan-table2.txt"), "plan-table2.txt"), actions);

  midas::scenario::Scenario scenario = midas::translate::translate(plan, library, "long plan");
  std::string xml = midas::scenario::write_isen_xml(scenario);

  std::vector<Row> rows;
  rows.push_back(time("read handler library (YAML)", runs,
                      [&] { (void)midas::translate::read_handler_library(library_text, "handlers.yaml"); }));
  rows.push_back(time("translate plan -> scenario", runs,
                      [&] { scenario = midas::translate::translate(plan, library, "long plan"); }));
  rows.push_back(time("write ISEN XML", runs, [&] { xml = midas::scenario::write_isen_xml(scenario); }));
  rows.push_back(time("translate + write ISEN XML", runs, [&] {
    xml = midas::scenario::write_isen_xml(midas::translate::translate(plan, library, "long plan"));
  }));
  rows.push_back(time("read ISEN XML back (with checks)", runs,
                      [&] { (void)midas::scenario::read_isen_xml(xml, "long.xml"); }));
  rows.push_back(time("write DOT", runs, [&] { (void)midas::scenario::write_dot(scenario); }));
  rows.push_back(time("write SCXML", runs, [&] { (void)midas::scenario::write_scxml(scenario); }));

  std::size_t states = scenario.sequences[0].states.size() + 1;
  std::printf("scenario bench: %zu actions -> %zu states, ISEN XML %.1f KiB; %d runs per row\n\n", actions, states,
              static_cast<double>(xml.size()) / 1024.0, runs);
  std::printf("| %-34s | %10s | %10s | %10s | %10s |\n", "step", "median ms", "min ms", "max ms", "cpu ms");
  std::string dash(12, '-');
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), dash.c_str(), dash.c_str(), dash.c_str(), dash.c_str());
  for (const auto& r : rows)
    std::printf("| %-34s | %10.3f | %10.3f | %10.3f | %10.3f |\n", r.name.c_str(), r.ms[r.ms.size() / 2], r.ms.front(),
                r.ms.back(), r.cpu_ms[r.cpu_ms.size() / 2]);
  return 0;
}
