#include "scenario/formats.hpp"

#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

namespace midas::scenario {

const NamedRegistry<ScenarioFormat>& scenario_formats() {
  static const NamedRegistry<ScenarioFormat> registry{
      "scenario format",
      {
          {"isen", "the seed's ISEN XML, which midas exec and midas run read", write_isen_xml},
          {"dot", "Graphviz, drawn as IsenEdit draws the automaton (dot -Tsvg)", write_dot},
          {"scxml", "W3C SCXML, which standard engines (Qt 6's) run as midas exec does", write_scxml},
      }};
  return registry;
}

}  // namespace midas::scenario
