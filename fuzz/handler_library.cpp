// Fuzzes the handler-library reader: any YAML is refused with located diagnostics or read; a
// library that is read translates a one-step plan of each of its operators, or refuses it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "common/diagnostic.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  midas::translate::HandlerLibrary lib;
  try {
    lib = midas::translate::read_handler_library(text, "fuzz.yaml");
  } catch (const midas::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.yaml" || d.message.empty()) std::abort();
    return 0;
  }
  midas::plan::Plan plan;
  for (const auto& op : lib.operators) {
    midas::plan::PlanStep step;
    step.action = op.name;
    for (std::size_t i = 0; i < op.parameters.size(); ++i) step.args.push_back("o" + std::to_string(i));
    plan.steps.push_back(step);
  }
  try {
    (void)midas::translate::translate(plan, lib, "fuzz.plan");
  } catch (const midas::InputError&) {
  }
  return 0;
}
