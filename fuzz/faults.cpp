// Fuzzes the fault parser: every input is refused with an InputError that names the text, or
// parses to a fault whose text is the input and whose time is not negative.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "../tests/robot/corridor.hpp"
#include "robot/faults.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const midas::world::World world = midas::robot::testing::corridor();
  std::string text(reinterpret_cast<const char*>(data), size);
  const midas::SourceLocation where{"--fault", 0, 0};
  try {
    midas::robot::Fault f = midas::robot::parse_fault(text, where);
    if (f.text != text || f.at.count() < 0) std::abort();
    midas::robot::check_fault(f, world, where);
  } catch (const midas::InputError& e) {
    if (e.diagnostics().empty() || e.diagnostics()[0].message.find("fault '") != 0) std::abort();
  }
  return 0;
}
