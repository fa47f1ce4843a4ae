// Fuzzes loading and running: any scenario the XML reader accepts is either refused by the
// executor's checks with located diagnostics, or runs (built-ins, stubs for unknown handlers,
// each awaited event posted once) for a bounded number of ticks without crashing.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "common/diagnostic.hpp"
#include "exec/compiled.hpp"
#include "exec/executor.hpp"
#include "exec/stubs.hpp"
#include "scenario/isen_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  midas::scenario::Scenario s;
  try {
    s = midas::scenario::read_isen_xml(text, "fuzz.xml");
  } catch (const midas::InputError&) {
    return 0;  // the reader's own fuzz target checks its refusals
  }
  midas::exec::HandlerRegistry handlers = midas::exec::HandlerRegistry::with_builtins();
  midas::exec::add_stub_handlers(s, handlers);
  midas::exec::CompiledScenario compiled;
  try {
    compiled = midas::exec::compile(s, handlers);
  } catch (const midas::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.xml" || d.where.line < 1 || d.message.empty()) std::abort();
    return 0;
  }
  midas::exec::ExecOptions options;
  options.max_ticks = 64;
  midas::exec::Executor ex(compiled, options);
  for (std::size_t i = 0; i < compiled.events.size(); ++i)
    ex.schedule_event(compiled.events[i], std::chrono::milliseconds(10) * static_cast<int>(i % 8));
  midas::exec::RunResult r = ex.run();
  if (r.agents.size() != compiled.agents.size()) std::abort();
  return 0;
}
