#pragma once
// The typed abstract syntax of a PDDL domain and problem, after name resolution and type checking:
// predicates, types, objects and parameters are referred to by index, and every element keeps its
// source location for later diagnostics.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::pddl {

inline constexpr int kRootType = 0;     // "object"
inline constexpr int kEquality = -1;    // the predicate index of "="

struct Type {
  std::string name;
  int parent = -1;  // -1 only for the root type "object"
  // Parents beyond the first, when the domain declares the type again under another (IPC's
  // storage: "area ... - object" then "area crate - surface"): a subtype of each, as Fast
  // Downward reads it.
  std::vector<int> more_parents;
  SourceLocation where;
};

// A parameter, constant or object, typed by one type or by (either t1 t2 ...).
struct TypedName {
  std::string name;
  std::vector<int> types;
  SourceLocation where;
};

struct Predicate {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

struct Function {
  std::string name;
  std::vector<TypedName> params;
  SourceLocation where;
};

// In an action, a term is one of its parameters or a constant of the domain; in a problem, terms
// are objects (the domain's constants first, then the problem's objects).
struct Term {
  bool is_variable = false;
  int index = 0;
  bool operator==(const Term&) const = default;
};

struct Atom {
  int predicate = 0;  // index into Domain::predicates, or kEquality
  std::vector<Term> args;
  SourceLocation where;
};

struct Literal {
  Atom atom;
  bool negated = false;
};

// What an action adds to total-cost: nothing (cost 0 under a metric), a number, or a static
// function term such as (drive-time ?from ?to) whose values the problem's init gives.
// The largest action cost midas reads: a plan's cost and the heuristics' sums of such costs stay
// far inside 64 bits (2^31 operators of this cost along a path of 2^31 states), where sums of
// 2^62 overflowed. Larger costs are refused where they are written.
inline constexpr std::int64_t kMaxActionCost = 2147483647;

struct CostTerm {
  enum class Kind { None, Constant, Function };
  Kind kind = Kind::None;
  std::int64_t value = 0;
  int function = 0;
  std::vector<Term> args;
  SourceLocation where;
};

struct Action {
  std::string name;
  std::vector<TypedName> params;
  std::vector<Literal> precondition;  // a conjunction
  std::vector<Atom> add, del;
  CostTerm cost;
  SourceLocation where;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;
  std::vector<Type> types;          // types[0] is "object"
  std::vector<TypedName> constants;
  std::vector<Predicate> predicates;
  std::vector<Function> functions;
  std::vector<Action> actions;
  int total_cost_function = -1;     // index of (total-cost) in functions, if declared
  std::vector<Diagnostic> warnings;

  int find_type(const std::string& name) const;
  int find_predicate(const std::string& name) const;
  int find_function(const std::string& name) const;
  bool is_subtype(int type, int ancestor) const;
  // Whether an object typed `have` fits a place typed `want` (each may be an either-list).
  bool fits(const std::vector<int>& have, const std::vector<int>& want) const;
};

struct FunctionValue {
  int function = 0;
  std::vector<int> args;  // object indices
  bool operator<(const FunctionValue& o) const {
    return function != o.function ? function < o.function : args < o.args;
  }
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<TypedName> objects;   // the domain's constants first
  std::vector<Atom> init;           // ground: every term is an object
  std::map<FunctionValue, std::int64_t> function_values;
  std::vector<Literal> goal;        // a conjunction of ground literals
  bool minimize_total_cost = false; // (:metric minimize (total-cost))
  std::vector<Diagnostic> warnings;

  int find_object(const std::string& name) const;
};

// Renders an atom of the problem as "(name arg ...)".
std::string to_string(const Domain& d, const Problem& p, const Atom& a);

}  // namespace midas::pddl
