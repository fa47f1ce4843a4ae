#pragma once
// PDDL is written in S-expressions: the reader turns text into a tree of lists and atoms, each
// with its source location, and lower-cases every name (PDDL names are case-insensitive).
#include <memory>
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

// Reads one top-level list an element at a time, and any element that is a list again element
// by element, so that a parser meets a file's first error before the rest is read: a 50 MB
// problem whose line 1 is wrong is refused at once, not after a tree of the whole file is built.
class SExprStream {
 public:
  SExprStream(std::string_view text, const std::string& file);
  ~SExprStream();
  SExprStream(const SExprStream&) = delete;
  SExprStream& operator=(const SExprStream&) = delete;

  // Enters the top-level list (the errors of read_sexpr for a file that does not start with one);
  // returns its '(' as an empty list with a location.
  SExpr open_top();
  // The next element of the innermost open list into `out`; false at its ')', which closes it
  // (after the top-level list's, nothing but blanks and comments may follow).
  bool next(SExpr& out);
  // When the next element of the innermost open list is a list that starts with an atom, that
  // atom lower-cased; "" otherwise. Reads nothing.
  std::string peek_head();
  // Enters the next element, a list (peek_head() said so), and returns it as an empty list with
  // its location; next() then gives its elements.
  SExpr open_list();

 private:
  friend SExpr read_sexpr(std::string_view text, const std::string& file);
  SExpr read_whole();
  class Impl;
  std::unique_ptr<Impl> impl_;
};

inline constexpr int kMaxDepth = 200;

}  // namespace midas::pddl
