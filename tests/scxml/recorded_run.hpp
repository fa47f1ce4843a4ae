#pragma once
// midas's own run of a scenario, read back from its executor trace (`midas exec --trace`,
// `midas run --trace`): the events of each tick, the states entered and the handlers called.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace midas::scxml_check {

struct CallSeen {
  std::uint64_t tick = 0;
  std::string handler;
  nlohmann::json args = nlohmann::json::object();  // every parameter, defaults included
  nlohmann::json result;                           // null when the handler returns nothing
};

struct EntrySeen {
  std::uint64_t tick = 0;
  std::string agent;
  std::string state;
  bool operator==(const EntrySeen&) const = default;
};

struct RecordedRun {
  std::uint64_t last_tick = 0;
  std::map<std::uint64_t, std::vector<std::string>> events;  // delivered at each tick, in order
  std::vector<CallSeen> calls;
  std::vector<EntrySeen> entries;
  bool all_ended = false;  // the run ended because every agent had ended
};

// Throws std::runtime_error naming file:line for what the SCXML engine cannot replay: a trace of
// several runs (a mission that replanned), an entry refused by the entry check, a failed handler,
// a stop request.
RecordedRun read_recorded_run(const std::string& path);

}  // namespace midas::scxml_check
