#pragma once
// Reading back the executor's JSON Lines trace (trace_writer.hpp), and printing it for a person:
// `midas trace FILE`.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace midas::exec {

struct TraceLine {
  int line = 0;  // in the file, 1-based
  std::uint64_t tick = 0;
  double time = 0;  // seconds since the run started
  std::string kind;
  // Every other field in file order, its value as compact JSON text ("\"S1\"", "3", "{...}").
  std::vector<std::pair<std::string, std::string>> fields;

  const std::string* json(std::string_view key) const;  // nullptr when absent
  // A string field's contents without quotes; any other field's JSON text; "" when absent.
  std::string text(std::string_view key) const;
};

struct Trace {
  std::vector<TraceLine> lines;
  // The last line had no newline and did not parse: the writer was stopped in the middle of it.
  bool truncated = false;
};

// Throws InputError naming file:line:col for a line that is not a trace record (not JSON, not an
// object, no tick, time or kind).
Trace read_trace(std::string_view text, const std::string& file = {});
Trace read_trace_file(const std::string& path);

// One line for a person, e.g. "    12   0.120 s  Automate1  S1 ON_ENTRY Foo(x=1) = 3 -> $y".
std::string format_trace_line(const TraceLine& line);

}  // namespace midas::exec
