// Fuzzes the ISEN XML reader: any input is either refused with located diagnostics or read; a
// scenario that is read writes back to XML that reads as the same scenario, and its DOT and SCXML
// views can be written.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "common/diagnostic.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  midas::scenario::Scenario s;
  try {
    s = midas::scenario::read_isen_xml(text, "fuzz.xml");
  } catch (const midas::InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.xml" || d.where.line < 1 || d.where.column < 1 || d.message.empty()) std::abort();
    (void)e.format(text);
    return 0;
  }
  std::string xml = midas::scenario::write_isen_xml(s);
  midas::scenario::Scenario again;
  try {
    again = midas::scenario::read_isen_xml(xml, "again.xml");
  } catch (const midas::InputError&) {
    std::abort();  // what the writer wrote must read back
  }
  if (!(again == s)) std::abort();
  (void)midas::scenario::write_dot(s);
  (void)midas::scenario::write_scxml(s);
  return 0;
}
