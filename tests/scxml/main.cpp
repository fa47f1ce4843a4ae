// scxml_engine_check SCENARIO.xml TRACE.jsonl [--chart FILE.scxml]
//
// Loads the SCXML view of an ISEN scenario into Qt 6's SCXML engine, drives it with the events of
// midas's run of the same scenario (its trace) and compares the states entered and the handlers
// called, tick by tick, with that run. Exit status 0 when they are the same, 1 when they differ
// or the engine refuses the chart, 2 on bad input. --chart takes the SCXML from a file instead of
// exporting it (to check an export made by another version).
#include <QCoreApplication>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/files.hpp"
#include "engine_run.hpp"
#include "platform.hpp"
#include "recorded_run.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

namespace {

using namespace midas;
using namespace midas::scxml_check;

std::vector<std::string> handler_names(const scenario::Scenario& s) {
  std::set<std::string> names;
  auto note = [&](const std::vector<scenario::HandlerCall>& calls) {
    for (const auto& c : calls) names.insert(c.handler);
  };
  auto visit = [&](const scenario::State& st) {
    for (const auto* list : {&st.on_entry, &st.on_do, &st.on_exit}) note(*list);
    for (const auto& t : st.triggers) {
      note(t.actions);
      if (t.kind == scenario::Trigger::Kind::Condition) names.insert(t.condition.handler);
    }
  };
  for (const auto& seq : s.sequences) {
    if (seq.all_states) visit(*seq.all_states);
    for (const auto& st : seq.states) visit(st);
  }
  return {names.begin(), names.end()};
}

std::string entry_text(const EntrySeen& e) { return "tick " + std::to_string(e.tick) + " " + e.agent + " enters " + e.state; }

// The first difference between the two lists of entries, or "".
std::string entries_difference(const std::vector<EntrySeen>& want, const std::vector<EntrySeen>& got) {
  std::size_t n = std::min(want.size(), got.size());
  for (std::size_t i = 0; i < n; ++i)
    if (!(want[i] == got[i]))
      return "state entry " + std::to_string(i + 1) + ": midas: " + entry_text(want[i]) + "; Qt: " + entry_text(got[i]);
  if (want.size() > n) return "midas then: " + entry_text(want[n]) + "; Qt enters no more states";
  if (got.size() > n) return "Qt then: " + entry_text(got[n]) + "; midas enters no more states";
  return {};
}

int check(const std::string& scenario_path, const std::string& trace_path, const std::string& chart_path) {
  std::string text = read_file(scenario_path);
  scenario::Scenario sc;
  std::string chart;
  try {
    sc = scenario::read_isen_xml(text, scenario_path);
    chart = chart_path.empty() ? scenario::write_scxml(sc) : read_file(chart_path);
  } catch (const InputError& e) {
    std::cerr << e.format(text) << "\n";
    return 2;
  }
  RecordedRun recorded;
  try {
    recorded = read_recorded_run(trace_path);
  } catch (const std::exception& e) {
    std::cerr << "scxml_engine_check: error: " << e.what() << "\n";
    return 2;
  }
  EngineRun qt = run_in_qt(chart, handler_names(sc), recorded);
  for (const auto& p : qt.problems) std::cout << "Qt: " << p << "\n";
  std::vector<std::string> differences;
  if (!qt.problems.empty()) differences.push_back("the engine reported problems");
  if (!qt.divergence.empty()) differences.push_back(qt.divergence);
  if (qt.divergence.empty() && qt.calls.size() < recorded.calls.size())
    differences.push_back("midas then calls " + call_text(recorded.calls[qt.calls.size()]) + "; Qt calls no more");
  if (std::string d = entries_difference(recorded.entries, qt.entries); !d.empty()) differences.push_back(d);
  if (recorded.all_ended != qt.finished)
    differences.push_back(recorded.all_ended ? "every agent of midas's run ended; the chart did not finish"
                                             : "the chart finished; midas's run did not end");
  std::printf("%s: %llu ticks; midas: %zu states entered, %zu handler calls; Qt: %zu states entered, %zu handler calls\n",
              scenario_path.c_str(), static_cast<unsigned long long>(recorded.last_tick), recorded.entries.size(),
              recorded.calls.size(), qt.entries.size(), qt.calls.size());
  for (const auto& d : differences) std::cout << "  differs: " << d << "\n";
  std::cout << (differences.empty() ? "the same run\n" : "not the same run\n");
  return differences.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string chart;
  auto flag = std::find(args.begin(), args.end(), "--chart");
  if (flag != args.end() && flag + 1 != args.end()) {
    chart = *(flag + 1);
    args.erase(flag, flag + 2);
  }
  if (args.size() != 2) {
    std::cerr << "usage: scxml_engine_check SCENARIO.xml TRACE.jsonl [--chart FILE.scxml]\n";
    return 2;
  }
  int qt_argc = 1;
  QCoreApplication app(qt_argc, argv);
  try {
    return check(args[0], args[1], chart);
  } catch (const std::exception& e) {
    std::cerr << "scxml_engine_check: error: " << e.what() << "\n";
    return 2;
  }
}
