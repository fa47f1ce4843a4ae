#pragma once
// The exported chart run in Qt 6's SCXML engine (QScxmlStateMachine, ECMAScript data model),
// driven as midas's executor was: at each tick, the events midas delivered at that tick as
// external events, then the tick event. The handlers are platform functions (platform.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "recorded_run.hpp"

namespace midas::scxml_check {

struct EngineRun {
  std::vector<EntrySeen> entries;
  std::vector<CallSeen> calls;
  std::string divergence;             // the first call that differed from midas's, if any
  std::vector<std::string> problems;  // the engine's parse errors and warnings
  bool finished = false;              // the chart reached its top-level <final>
  std::uint64_t ticks = 0;            // the last tick sent
};

// `chart`: the SCXML text as write_scxml writes it; `handlers`: every handler the scenario calls.
// A QCoreApplication must exist.
EngineRun run_in_qt(const std::string& chart, const std::vector<std::string>& handlers, const RecordedRun& recorded);

}  // namespace midas::scxml_check
