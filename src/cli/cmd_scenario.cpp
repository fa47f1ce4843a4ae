// `midas scenario check FILE` and `midas scenario convert FILE --format FORMAT`: read an
// ISEN scenario with every check of the reader, then report or convert it.
#include <iostream>
#include <map>
#include <memory>

#include "cli/command.hpp"
#include "cli/registry_choice.hpp"
#include "cli/scenario_output.hpp"
#include "scenario/isen_xml.hpp"
#include "common/files.hpp"

namespace {

struct Options {
  std::string file, output, format = "dot";
};

int run(CLI::App* check, const Options& o) {
  std::map<std::string, std::string> sources;
  try {
    sources[o.file] = midas::read_file(o.file);
    midas::scenario::Scenario s = midas::scenario::read_isen_xml(sources[o.file], o.file);
    if (check->parsed()) {
      std::size_t states = 0;
      for (const auto& seq : s.sequences) states += seq.states.size() + (seq.all_states ? 1 : 0);
      std::cout << o.file << ": ok: " << s.variables.size() << " constants and variables, " << s.sequences.size()
                << (s.sequences.size() == 1 ? " sequence, " : " sequences, ") << states << " states, "
                << s.agents.size() << (s.agents.size() == 1 ? " agent\n" : " agents\n");
    } else {
      midas::cli::emit(o.output, midas::cli::render_scenario(s, o.format));
    }
  } catch (const midas::InputError& e) {
    midas::cli::print_input_error(e, sources);
    return midas::cli::kInputError;
  }
  return midas::cli::kOk;
}

const midas::cli::Registrar reg{{"scenario", "Check an ISEN scenario file, or convert it to DOT or SCXML",
                                 [](CLI::App& app) {
                                   auto o = std::make_shared<Options>();
                                   app.require_subcommand(1);
                                   CLI::App* check = app.add_subcommand("check", "Read FILE with every check; exit 2 on a problem");
                                   check->add_option("FILE", o->file, "ISEN scenario (XML)")->required();
                                   CLI::App* convert = app.add_subcommand(
                                       "convert", "Write FILE in another format (" +
                                                      midas::scenario::scenario_formats().name_list() + ")");
                                   convert->add_option("FILE", o->file, "ISEN scenario (XML)")->required();
                                   convert->add_option("-o,--output", o->output, "Write here (default: stdout)");
                                   midas::cli::add_registry_option(*convert, "--format", o->format,
                                                                   midas::scenario::scenario_formats());
                                   return midas::cli::Runner([o, check] { return run(check, *o); });
                                 },
                                 31}};

}  // namespace
