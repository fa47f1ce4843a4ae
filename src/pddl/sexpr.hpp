#pragma once
// PDDL is written in S-expressions: the reader turns text into a tree of lists and atoms, each
// with its source location, and lower-cases every name (PDDL names are case-insensitive).
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::pddl {

struct SExpr {
  bool is_list = false;
  std::string atom;            // lower-cased text of an atom
  std::vector<SExpr> items;    // children of a list
  int line = 0, column = 0;    // where the atom or the list's '(' starts
  int end_line = 0, end_column = 0;  // for lists: where the ')' is

  bool is_atom() const { return !is_list; }
  bool is_atom(std::string_view text) const { return !is_list && atom == text; }
  // The list's first element when it is an atom ("and", ":action", ...), else "".
  const std::string& head() const;
};

// Reads exactly one top-level expression (comments start with ';'). Throws InputError with the
// file, line and column of the first problem. Nesting deeper than kMaxDepth is refused.
SExpr read_sexpr(std::string_view text, const std::string& file);

inline constexpr int kMaxDepth = 200;

}  // namespace midas::pddl
