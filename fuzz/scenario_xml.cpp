// Fuzzes the ISEN XML reader: any input is either refused with located diagnostics or read; a
// scenario that is read writes back to XML that reads as the same scenario, and its DOT and SCXML
// views can be written. The reader's two ways agree: what the direct reading (XmlTokens) does not
// leave to pugixml, it reads as pugixml's DOM does, to the same scenario at the same places or to
// the same diagnostics.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"
#include "scenario/xml_events.hpp"
#include "../tests/support/scenario_locations.hpp"

namespace {

using namespace midas;
using namespace midas::scenario;

using midas::testing::locations;

struct Outcome {
  std::optional<Scenario> scenario;
  std::vector<Diagnostic> problems;
};

bool same(const Outcome& a, const Outcome& b) {
  if (a.scenario.has_value() != b.scenario.has_value()) return false;
  if (a.scenario) return *a.scenario == *b.scenario && locations(*a.scenario) == locations(*b.scenario);
  if (a.problems.size() != b.problems.size()) return false;
  for (std::size_t i = 0; i < a.problems.size(); ++i) {
    const Diagnostic &x = a.problems[i], &y = b.problems[i];
    if (x.where.line != y.where.line || x.where.column != y.where.column || x.message != y.message) return false;
  }
  return true;
}

template <class Read>
Outcome outcome(Read read, std::string_view text) {
  Outcome o;
  try {
    o.scenario = read(text, "fuzz.xml");
  } catch (const InputError& e) {
    o.problems = e.diagnostics();
  }
  return o;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    Outcome direct = outcome(read_isen_xml_tokens, text);
    if (!same(direct, outcome(read_isen_xml_dom, text))) std::abort();
  } catch (const NeedsDom&) {
    // left to pugixml, as read_isen_xml does
  }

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
  (void)write_scxml(s);
  return 0;
}
