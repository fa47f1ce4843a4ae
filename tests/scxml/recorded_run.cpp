#include "recorded_run.hpp"

#include <fstream>
#include <stdexcept>

namespace midas::scxml_check {

RecordedRun read_recorded_run(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the trace");
  RecordedRun run;
  int runs = 0;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    auto fail = [&](const std::string& why) { throw std::runtime_error(path + ":" + std::to_string(number) + ": " + why); };
    if (text.empty()) continue;
    nlohmann::json line;
    try {
      line = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      fail(std::string("not a trace record: ") + e.what());
    }
    const std::string kind = line.value("kind", "");
    const std::uint64_t tick = line.value("tick", std::uint64_t{0});
    if (kind == "run_start") {
      if (++runs > 1) fail("a second run in one trace; give the trace of one run");
    } else if (kind == "event") {
      run.events[tick].push_back(line.at("name").get<std::string>());
    } else if (kind == "transition") {
      run.entries.push_back({tick, line.at("agent").get<std::string>(), line.at("to").get<std::string>()});
    } else if (kind == "call") {
      run.calls.push_back({tick, line.at("handler").get<std::string>(), line.value("args", nlohmann::json::object()),
                           line.value("result", nlohmann::json())});
    } else if (kind == "refused") {
      fail("an entry refused by the entry check, which an SCXML chart has not");
    } else if (kind == "error") {
      fail("a failed handler: the SCXML engine's platform functions do not fail");
    } else if (kind == "run_end") {
      run.last_tick = tick;
      const std::string reason = line.value("reason", "");
      if (reason == "stop requested") fail("the run was stopped; give a run that ended or reached its tick limit");
      run.all_ended = reason == "all agents ended";
    }
  }
  if (runs == 0) throw std::runtime_error(path + ": no run_start record: not an executor trace");
  return run;
}

}  // namespace midas::scxml_check
