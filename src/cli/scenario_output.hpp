#pragma once
// Shared by `midas translate` and `midas scenario`: the output formats of a scenario, and input
// errors printed with the offending source line under each message.
#include <iostream>
#include <map>
#include <string>

#include "common/diagnostic.hpp"
#include "scenario/dot.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

namespace midas::cli {

inline const std::map<std::string, std::string>& scenario_formats() {
  static const std::map<std::string, std::string> formats{{"isen", "isen"}, {"dot", "dot"}, {"scxml", "scxml"}};
  return formats;
}

inline std::string render_scenario(const scenario::Scenario& s, const std::string& format) {
  if (format == "dot") return scenario::write_dot(s);
  if (format == "scxml") return scenario::write_scxml(s);
  return scenario::write_isen_xml(s);
}

// Each diagnostic with the line it points at, taken from the file it names among `sources`
// (file name -> text).
inline void print_input_error(const InputError& e, const std::map<std::string, std::string>& sources) {
  for (const auto& d : e.diagnostics()) {
    auto it = sources.find(d.where.file);
    std::cerr << format_diagnostic(d, it == sources.end() ? std::string_view{} : std::string_view(it->second)) << "\n";
  }
}

}  // namespace midas::cli
