#include "pddl/ast.hpp"

namespace midas::pddl {

int Domain::find_type(const std::string& n) const {
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i].name == n) return static_cast<int>(i);
  return -1;
}

int Domain::find_predicate(const std::string& n) const {
  for (std::size_t i = 0; i < predicates.size(); ++i)
    if (predicates[i].name == n) return static_cast<int>(i);
  return -1;
}

int Domain::find_function(const std::string& n) const {
  for (std::size_t i = 0; i < functions.size(); ++i)
    if (functions[i].name == n) return static_cast<int>(i);
  return -1;
}

bool Domain::is_subtype(int type, int ancestor) const {
  // Bounded walk: the parser refuses cycles, the bound guards against any that slip through.
  for (std::size_t steps = 0; type >= 0 && steps <= types.size(); ++steps) {
    if (type == ancestor) return true;
    type = types[type].parent;
  }
  return false;
}

bool Domain::fits(const std::vector<int>& have, const std::vector<int>& want) const {
  for (int h : have) {
    bool ok = false;
    for (int w : want) ok = ok || is_subtype(h, w);
    if (!ok) return false;
  }
  return true;
}

int Problem::find_object(const std::string& n) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == n) return static_cast<int>(i);
  return -1;
}

std::string to_string(const Domain& d, const Problem& p, const Atom& a) {
  std::string s = "(";
  s += a.predicate == kEquality ? std::string("=") : d.predicates[a.predicate].name;
  for (const auto& t : a.args) s += " " + p.objects[t.index].name;
  s += ")";
  return s;
}

}  // namespace midas::pddl
