#include "package/typed_problem.hpp"

#include <algorithm>
#include <cctype>

#include "pddl/parser.hpp"
#include "package/request_text.hpp"

namespace midas::package {
namespace {

using text::lower;

std::vector<std::string> words(std::string_view fact) {
  std::vector<std::string> out;
  std::string w;
  for (char c : fact) {
    if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
      if (!w.empty()) out.push_back(lower(w)), w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) out.push_back(lower(w));
  return out;
}

std::string type_text(const pddl::Domain& d, const std::vector<int>& types) {
  if (types.size() == 1) return d.types[types[0]].name;
  std::string s = "(either";
  for (int t : types) s += " " + d.types[t].name;
  return s + ")";
}

}  // namespace

pddl::Problem with_goal(const pddl::Domain& domain, pddl::Problem problem, std::string_view goal,
                        const std::string& file) {
  // The goal is read by the PDDL parser against the problem's objects, in their order (the
  // domain's constants first, as parse_problem puts them), so that its atoms' object indices are
  // the problem's.
  std::string text = "(define (problem goal) (:domain " + domain.name + ")\n(:objects";
  for (std::size_t i = domain.constants.size(); i < problem.objects.size(); ++i)
    text += " " + problem.objects[i].name + " - " + type_text(domain, problem.objects[i].types);
  text += ")\n(:init)\n(:goal\n";
  std::size_t goal_line = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  text += std::string(goal) + "\n))\n";
  try {
    pddl::Problem read = pddl::parse_problem(domain, text, file);
    problem.goal = std::move(read.goal);
  } catch (const InputError& e) {
    // Positions in the goal itself: its line of the wrapper is the request's line 1.
    std::vector<Diagnostic> out;
    for (Diagnostic d : e.diagnostics()) {
      if (d.where.line >= static_cast<int>(goal_line)) d.where.line -= static_cast<int>(goal_line) - 1;
      else d.where = SourceLocation{file, 1, 1};
      out.push_back(std::move(d));
    }
    throw InputError(std::move(out));
  }
  return problem;
}

std::string problem_text(const pddl::Domain& d, const pddl::Problem& p, std::string_view comment) {
  std::string o;
  if (!comment.empty()) {
    std::string flat(comment);
    std::replace(flat.begin(), flat.end(), '\n', ' ');
    std::replace(flat.begin(), flat.end(), '\r', ' ');
    o += "; " + flat + "\n";
  }
  o += "(define (problem " + (p.name.empty() ? std::string("problem") : p.name) + ")\n  (:domain " + d.name +
       ")\n  (:objects\n";
  // One line per type, in the order the types first appear.
  std::vector<std::string> order;
  std::vector<std::vector<std::string>> names;
  for (std::size_t i = d.constants.size(); i < p.objects.size(); ++i) {
    std::string t = type_text(d, p.objects[i].types);
    auto it = std::find(order.begin(), order.end(), t);
    if (it == order.end()) order.push_back(t), names.emplace_back();
    names[std::find(order.begin(), order.end(), t) - order.begin()].push_back(p.objects[i].name);
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    o += "   ";
    for (const std::string& n : names[k]) o += " " + n;
    o += " - " + order[k] + "\n";
  }
  o += "  )\n  (:init\n";
  for (const pddl::Atom& a : p.init) o += "    " + pddl::to_string(d, p, a) + "\n";
  for (const auto& [fv, value] : p.function_values) {
    o += "    (= (" + d.functions[fv.function].name;
    for (int arg : fv.args) o += " " + p.objects[arg].name;
    o += ") " + std::to_string(value) + ")\n";
  }
  if (p.minimize_total_cost) o += "    (= (total-cost) 0)\n";
  o += "  )\n  (:goal (and";
  for (const pddl::Literal& l : p.goal)
    o += l.negated ? " (not " + pddl::to_string(d, p, l.atom) + ")" : " " + pddl::to_string(d, p, l.atom);
  o += "))\n";
  if (p.minimize_total_cost) o += "  (:metric minimize (total-cost))";
  o += ")\n";
  return o;
}

bool atom_of(const pddl::Domain& domain, const pddl::Problem& problem, std::string_view fact, pddl::Atom& atom) {
  std::vector<std::string> w = words(fact);
  if (w.empty()) return false;
  int pred = domain.find_predicate(w[0]);
  if (pred < 0 || domain.predicates[pred].params.size() != w.size() - 1) return false;
  pddl::Atom a;
  a.predicate = pred;
  for (std::size_t i = 1; i < w.size(); ++i) {
    int o = problem.find_object(w[i]);
    if (o < 0) return false;
    a.args.push_back(pddl::Term{false, o});
  }
  atom = std::move(a);
  return true;
}

}  // namespace midas::package
