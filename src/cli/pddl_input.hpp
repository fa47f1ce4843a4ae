#pragma once
// Loading a domain and a problem for a subcommand: errors are printed with the offending source
// line and a caret, warnings too unless quiet, and an input error ends the command with status 2.
#include <string>

#include "pddl/ast.hpp"

namespace midas::cli {

struct PddlInput {
  pddl::Domain domain;
  pddl::Problem problem;
  double parse_seconds = 0;
};

PddlInput load_pddl(const std::string& domain_path, const std::string& problem_path, bool quiet);

// Prints an input error against the text of the file it names (if readable) and throws Exit{2}.
[[noreturn]] void report_input_error(const InputError& e);

}  // namespace midas::cli
