#pragma once
// Shared by `midas translate` and `midas scenario`: a scenario written in a format of the
// registry (scenario/formats.hpp), and input errors printed with the offending source line under
// each message.
#include <iostream>
#include <map>
#include <string>

#include "common/diagnostic.hpp"
#include "scenario/formats.hpp"

namespace midas::cli {

// `format` is a name of the registry (the CLI refuses any other; here it would throw).
inline std::string render_scenario(const scenario::Scenario& s, const std::string& format) {
  return scenario::scenario_formats().at(format).write(s);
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
