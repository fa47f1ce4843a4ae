// Times the scenario stage on a long plan with Google Benchmark: translating a 1,000-action SAM
// plan with the SAM handler library, writing its ISEN XML, reading that XML back (with every
// check), and writing the DOT and SCXML views. One row per step: wall and CPU time per run.
//   usage: bench_translate [--actions=N] [--benchmark_repetitions=R ...]   (default 1000 actions)
// Google Benchmark's own flags apply (--benchmark_filter, --benchmark_format=json, ...).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <benchmark/benchmark.h>

#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"

namespace {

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

// The inputs every benchmark shares, made once.
struct Inputs {
  std::string library_text;
  midas::translate::HandlerLibrary library;
  midas::plan::Plan plan;
  midas::scenario::Scenario scenario;
  std::string xml;
};

Inputs& inputs(std::size_t actions = 0) {
  static Inputs in = [actions] {
    const std::string sam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";
    Inputs i;
    i.library_text = midas::read_file(sam + "handlers.yaml");
    i.library = midas::translate::read_handler_library(i.library_text, "handlers.yaml");
    i.plan = long_plan(midas::plan::read_plan(midas::read_file(sam + "plan-table2.txt"), "plan-table2.txt"), actions);
    i.scenario = midas::translate::translate(i.plan, i.library, "long plan");
    i.xml = midas::scenario::write_isen_xml(i.scenario);
    return i;
  }();
  return in;
}

void read_handler_library(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(midas::translate::read_handler_library(inputs().library_text, "handlers.yaml"));
}

void translate_plan(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(midas::translate::translate(inputs().plan, inputs().library, "long plan"));
}

void write_isen_xml(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(midas::scenario::write_isen_xml(inputs().scenario));
}

void translate_and_write_isen_xml(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(
        midas::scenario::write_isen_xml(midas::translate::translate(inputs().plan, inputs().library, "long plan")));
}

void read_isen_xml_back(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(midas::scenario::read_isen_xml(inputs().xml, "long.xml"));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * inputs().xml.size()));
}

void write_dot(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(midas::scenario::write_dot(inputs().scenario));
}

void write_scxml(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(midas::scenario::write_scxml(inputs().scenario));
}

}  // namespace

BENCHMARK(read_handler_library)->Unit(benchmark::kMillisecond);
BENCHMARK(translate_plan)->Unit(benchmark::kMillisecond);
BENCHMARK(write_isen_xml)->Unit(benchmark::kMillisecond);
BENCHMARK(translate_and_write_isen_xml)->Unit(benchmark::kMillisecond);
BENCHMARK(read_isen_xml_back)->Unit(benchmark::kMillisecond);
BENCHMARK(write_dot)->Unit(benchmark::kMillisecond);
BENCHMARK(write_scxml)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::size_t actions = 1000;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--actions=", 10) == 0) {
      actions = std::strtoul(argv[i] + 10, nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: bench_translate [--actions=N] [--benchmark_...]\n");
      return 2;
    }
  }
  if (actions == 0) {
    std::fprintf(stderr, "bench_translate: --actions must be a positive number\n");
    return 2;
  }
  const Inputs& in = inputs(actions);
  std::printf("scenario bench: %zu actions -> %zu states, ISEN XML %.1f KiB, SCXML %.1f KiB\n", actions,
              in.scenario.sequences[0].states.size() + 1, static_cast<double>(in.xml.size()) / 1024.0,
              static_cast<double>(midas::scenario::write_scxml(in.scenario).size()) / 1024.0);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
