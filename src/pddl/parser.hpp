#pragma once
// Parsing PDDL domain and problem files into the typed AST (pddl/ast.hpp).
//
// Supported: :strips, :typing (hierarchies, either), :negative-preconditions, :equality,
// domain :constants, :action-costs as the IPC defines it. A requirement outside that set is
// refused by name; a supported feature used without its requirement is read with a warning, as
// the reference planners do. Every error is an InputError with file, line and column.
#include <string>
#include <string_view>

#include "pddl/ast.hpp"

namespace midas::pddl {

Domain parse_domain(std::string_view text, const std::string& file);
Problem parse_problem(const Domain& domain, std::string_view text, const std::string& file);

}  // namespace midas::pddl
