#pragma once
// Loading a domain and a problem for a subcommand: errors are printed with the offending source
// line and a caret, warnings too unless quiet, and an input error ends the command with status 2.
#include <cstddef>
#include <string>

#include "pddl/ast.hpp"

namespace midas::cli {

struct PddlInput {
  pddl::Domain domain;
  pddl::Problem problem;
  double parse_seconds = 0;
};

// The largest IPC problem files are a few MB; a planner task grounded from 64 MB of PDDL would
// not fit in memory anyway.
inline constexpr std::size_t kMaxPddlBytes = std::size_t{64} << 20;

PddlInput load_pddl(const std::string& domain_path, const std::string& problem_path, bool quiet);

// Prints an input error against the text of the file it names (if readable) and throws Exit{2}.
[[noreturn]] void report_input_error(const InputError& e);

}  // namespace midas::cli
