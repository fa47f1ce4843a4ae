#pragma once
// Parsing PDDL domain and problem files into the typed AST (pddl/ast.hpp).
//
// Supported: :strips, :typing (hierarchies, either, a type under several parents),
// :negative-preconditions, :equality, domain :constants, :action-costs as the IPC defines it.
// ADL's requirements (and :fluents) may be declared, as IPC domains do that use none of it; each
// construct they allow is refused where it is used, by name. Other requirements are refused by
// name; a supported feature used without its requirement is read with a warning, as the
// reference planners do. A '?' starts a variable wherever it stands. Sections are read and
// checked one at a time, so the first error is the one reported. Every error is an InputError
// with file, line and column.
#include <string>
#include <string_view>

#include "pddl/ast.hpp"

namespace midas::pddl {

Domain parse_domain(std::string_view text, const std::string& file);
Problem parse_problem(const Domain& domain, std::string_view text, const std::string& file);

}  // namespace midas::pddl
