#pragma once
// The registry of scenario formats: one row per format, in formats.cpp, where each is declared
// with its help. `midas translate --format` and `midas scenario convert --format` take their
// choices, their refusal of an unknown name and their help from it (cli/registry_choice.hpp), so
// adding a format is its writer (any file of src/scenario) and one row there. No writer takes
// options yet; one that does declares them in its row, with their help.
#include <string>

#include "common/named_registry.hpp"
#include "scenario/scenario.hpp"

namespace midas::scenario {

struct ScenarioFormat {
  std::string name;
  std::string help;  // one line for --help and the manual
  std::string (*write)(const Scenario& scenario);
};

// Every format, in the order the help lists them (each command has its own default).
const NamedRegistry<ScenarioFormat>& scenario_formats();

}  // namespace midas::scenario
