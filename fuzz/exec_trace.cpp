// Fuzzes the trace reader and printer (`midas trace`): any input is either refused with a located
// diagnostic or read, and every line read prints.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "common/diagnostic.hpp"
#include "exec/trace_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    midas::exec::Trace trace = midas::exec::read_trace(text, "fuzz.jsonl");
    for (const auto& line : trace.lines) (void)midas::exec::format_trace_line(line);
  } catch (const midas::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.jsonl" || d.where.line < 1 || d.where.column < 1 || d.message.empty()) std::abort();
  }
  return 0;
}
