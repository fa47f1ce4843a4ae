#pragma once
// An option whose value names an entry of a registry (common/named_registry.hpp): its help, its
// choices shown in --help and its refusal of an unknown name all come from the registry.
#include <string>

#include <CLI/CLI.hpp>

#include "common/named_registry.hpp"

namespace midas::cli {

// Adds `--flag NAME` to `app`, storing into `value` (whose initial value is the default). `lead`
// goes before the registry's help ("Planner heuristic: "). An unknown name is refused with
// "--flag: unknown heuristic 'x'; known: lmcut, hmax, blind" and the input-error exit status.
template <typename Entry>
CLI::Option* add_registry_option(CLI::App& app, const std::string& flag, std::string& value,
                                 const NamedRegistry<Entry>& registry, const std::string& lead = "") {
  std::string choices;  // "{lmcut,hmax,blind}", as CLI11 shows its own sets
  for (const auto& name : registry.names()) choices += (choices.empty() ? "{" : ",") + name;
  CLI::Validator known(
      [&registry](std::string& name) { return registry.find(name) ? std::string() : registry.unknown(name); },
      choices + "}");
  return app.add_option(flag, value, lead + registry.help(value))->check(known);
}

}  // namespace midas::cli
