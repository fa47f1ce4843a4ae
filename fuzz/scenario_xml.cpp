// Fuzzes the ISEN XML reader (pugixml's DOM, src/scenario/isen_xml.cpp): any input is either
// refused with located diagnostics or read; a scenario that is read writes back to XML that reads
// as the same scenario, and its DOT and SCXML views can be written.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "common/diagnostic.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

using namespace midas;
using namespace midas::scenario;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);

  Scenario s;
  try {
    s = read_isen_xml(text, "fuzz.xml");
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics())
      if (d.where.file != "fuzz.xml" || d.where.line < 1 || d.where.column < 1 || d.message.empty()) std::abort();
    (void)e.format(text);
    return 0;
  }
  std::string xml = write_isen_xml(s);
  Scenario again;
  try {
    again = read_isen_xml(xml, "again.xml");
  } catch (const InputError&) {
    std::abort();  // what the writer wrote must read back
  }
  if (!(again == s)) std::abort();
  (void)write_dot(s);
  try {
    (void)write_scxml(s);
  } catch (const InputError&) {
    // The SCXML view refuses only an event named as its tick.
    bool waits_for_tick = false;
    for (const Sequence& seq : s.sequences) {
      for (const State& st : seq.states)
        for (const Trigger& t : st.triggers) waits_for_tick |= t.event == kScxmlTickEvent;
      if (seq.all_states)
        for (const Trigger& t : seq.all_states->triggers) waits_for_tick |= t.event == kScxmlTickEvent;
    }
    if (!waits_for_tick) std::abort();
  }
  return 0;
}
