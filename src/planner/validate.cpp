#include "planner/validate.hpp"

#include <set>

namespace midas::planner {
namespace {

using pddl::Atom;
using GroundAtom = std::vector<int>;  // predicate, then objects

GroundAtom ground(const Atom& a, const std::vector<int>& binding) {
  GroundAtom g{a.predicate};
  for (const auto& t : a.args) g.push_back(t.is_variable ? binding[t.index] : t.index);
  return g;
}

std::string name_of(const pddl::Domain& d, const pddl::Problem& p, const GroundAtom& g) {
  std::string s = "(" + (g[0] == pddl::kEquality ? std::string("=") : d.predicates[g[0]].name);
  for (std::size_t i = 1; i < g.size(); ++i) s += " " + p.objects[g[i]].name;
  return s + ")";
}

}  // namespace

Validation validate(const pddl::Domain& d, const pddl::Problem& p, const plan::Plan& plan) {
  Validation v;
  std::set<GroundAtom> state;
  for (const auto& a : p.init) state.insert(ground(a, {}));
  auto holds = [&](const GroundAtom& g) {
    if (g[0] == pddl::kEquality) return g[1] == g[2];
    return state.count(g) > 0;
  };

  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const auto& step = plan.steps[k];
    std::string where = "step " + std::to_string(k + 1) + " (" + step.ground_name() + "): ";
    auto fail = [&](const std::string& msg) {
      v.failed_step = static_cast<int>(k);
      v.message = where + msg;
      return v;
    };
    const pddl::Action* act = nullptr;
    for (const auto& a : d.actions)
      if (a.name == step.action) act = &a;
    if (!act) return fail("unknown action '" + step.action + "'");
    if (step.args.size() != act->params.size())
      return fail("action '" + act->name + "' takes " + std::to_string(act->params.size()) + " argument(s), " +
                  std::to_string(step.args.size()) + " given");
    std::vector<int> binding;
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      int o = p.find_object(step.args[i]);
      if (o < 0) return fail("unknown object '" + step.args[i] + "'");
      if (!d.fits(p.objects[o].types, act->params[i].types))
        return fail("object '" + step.args[i] + "' does not have the type of parameter " + act->params[i].name);
      binding.push_back(o);
    }
    for (const auto& lit : act->precondition) {
      GroundAtom g = ground(lit.atom, binding);
      if (holds(g) == lit.negated)
        return fail("precondition " + std::string(lit.negated ? "(not " : "") + name_of(d, p, g) +
                    (lit.negated ? ")" : "") + " does not hold");
    }
    if (p.minimize_total_cost) {
      const auto& c = act->cost;
      if (c.kind == pddl::CostTerm::Kind::Constant) {
        v.cost += c.value;
      } else if (c.kind == pddl::CostTerm::Kind::Function) {
        pddl::FunctionValue key{c.function, {}};
        for (const auto& t : c.args) key.args.push_back(t.is_variable ? binding[t.index] : t.index);
        auto it = p.function_values.find(key);
        if (it == p.function_values.end()) return fail("the problem gives no value for its cost term");
        v.cost += it->second;
      }
    } else {
      v.cost += 1;
    }
    for (const auto& a : act->del) state.erase(ground(a, binding));
    for (const auto& a : act->add) state.insert(ground(a, binding));
  }
  for (const auto& lit : p.goal) {
    GroundAtom g = ground(lit.atom, {});
    if (holds(g) == lit.negated) {
      v.message = "the plan ends without reaching the goal: " + std::string(lit.negated ? "(not " : "") +
                  name_of(d, p, g) + (lit.negated ? ")" : "") + " does not hold";
      return v;
    }
  }
  v.valid = true;
  v.message = "plan valid";
  return v;
}

}  // namespace midas::planner
