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
  // A walk over the parents, each type visited once: the parser refuses cycles, and a domain
  // that slips one through still ends.
  std::vector<int> stack{type};
  std::vector<bool> seen(types.size(), false);
  while (!stack.empty()) {
    int t = stack.back();
    stack.pop_back();
    if (t == ancestor) return true;
    if (t < 0 || t >= static_cast<int>(types.size()) || seen[t]) continue;
    seen[t] = true;
    stack.push_back(types[t].parent);
    for (int p : types[t].more_parents) stack.push_back(p);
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
