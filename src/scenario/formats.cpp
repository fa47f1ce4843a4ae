#include "scenario/formats.hpp"

#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

namespace midas::scenario {

const std::vector<ScenarioFormat>& scenario_formats() {
  static const std::vector<ScenarioFormat> formats = {
      {"isen", "the seed's ISEN XML, which midas exec and midas run read", write_isen_xml},
      {"dot", "Graphviz, drawn as IsenEdit draws the automaton (dot -Tsvg)", write_dot},
      {"scxml", "W3C SCXML, which standard engines (Qt 6's) run as midas exec does", write_scxml},
  };
  return formats;
}

const ScenarioFormat* find_scenario_format(std::string_view name) {
  for (const auto& f : scenario_formats())
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<std::string> scenario_format_names() {
  std::vector<std::string> names;
  for (const auto& f : scenario_formats()) names.push_back(f.name);
  return names;
}

std::string scenario_format_help(std::string_view default_name) {
  std::string text;
  for (const auto& f : scenario_formats()) {
    if (!text.empty()) text += "; ";
    text += f.name + (f.name == default_name ? " (default): " : ": ") + f.help;
  }
  return text;
}

}  // namespace midas::scenario
