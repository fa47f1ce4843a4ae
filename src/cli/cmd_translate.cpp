// `midas translate PLAN LIBRARY`: a plan and the domain's handler library in, the ISEN scenario
// (or its DOT or SCXML view) out. Nothing is written when an operator of the plan is missing
// from the library or any input is malformed.
#include <map>
#include <memory>

#include "cli/command.hpp"
#include "cli/registry_choice.hpp"
#include "cli/scenario_output.hpp"
#include "scenario/isen_xml.hpp"
#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "translate/handler_library.hpp"
#include "translate/translator.hpp"

namespace {

struct Options {
  std::string plan, library, output, format = "isen";
};

int run(const Options& o) {
  std::map<std::string, std::string> sources;
  try {
    sources[o.plan] = midas::read_file(o.plan);
    midas::plan::Plan plan = midas::plan::read_plan(sources[o.plan], o.plan);
    sources[o.library] = midas::read_file(o.library);
    midas::translate::HandlerLibrary library = midas::translate::read_handler_library(sources[o.library], o.library);
    midas::scenario::Scenario scenario = midas::translate::translate(plan, library, o.plan);
    midas::cli::emit(o.output, midas::cli::render_scenario(scenario, o.format));
  } catch (const midas::InputError& e) {
    midas::cli::print_input_error(e, sources);
    return midas::cli::kInputError;
  }
  return midas::cli::kOk;
}

const midas::cli::Registrar reg{{"translate", "Turn a plan into an ISEN scenario with a handler library",
                                 [](CLI::App& app) {
                                   auto o = std::make_shared<Options>();
                                   app.add_option("PLAN", o->plan, "Plan file (table, ipc or json, as `midas plan` writes)")
                                       ->required();
                                   app.add_option("LIBRARY", o->library, "Handler library of the domain (YAML)")->required();
                                   app.add_option("-o,--output", o->output, "Write the scenario here (default: stdout)");
                                   midas::cli::add_registry_option(app, "--format", o->format,
                                                                   midas::scenario::scenario_formats());
                                   return midas::cli::Runner([o] { return run(*o); });
                                 },
                                 30}};

}  // namespace
