#include "planner/validate.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

namespace midas::planner {
namespace {

using pddl::Atom;
using GroundAtom = std::vector<int>;

GroundAtom ground(const Atom& a, const std::vector<int>& binding) {
  GroundAtom g{a.predicate};
  for (const auto& t : a.args) g.push_back(t.is_variable ? binding[t.index] : t.index);
  return g;
}

bool holds_in(const std::set<GroundAtom>& state, const GroundAtom& g) {
  if (g[0] == pddl::kEquality) return g[1] == g[2];
  return state.count(g) > 0;
}

// What step k adds to total-cost under the problem's metric; nullopt when the problem gives no
// value for its cost term.
std::optional<std::int64_t> step_cost(const pddl::Problem& p, const pddl::Action& act, const std::vector<int>& binding) {
  if (!p.minimize_total_cost) return 1;
  const auto& c = act.cost;
  if (c.kind == pddl::CostTerm::Kind::Constant) return c.value;
  if (c.kind != pddl::CostTerm::Kind::Function) return 0;
  pddl::FunctionValue key{c.function, {}};
  for (const auto& t : c.args) key.args.push_back(t.is_variable ? binding[t.index] : t.index);
  auto it = p.function_values.find(key);
  if (it == p.function_values.end()) return std::nullopt;
  return it->second;
}

}  // namespace

PlanProgress::PlanProgress(const pddl::Domain& d, const pddl::Problem& p, const plan::Plan& plan)
    : domain_(d), problem_(p) {
  for (const auto& a : p.init) state_.insert(ground(a, {}));
  steps_.reserve(plan.steps.size());
  for (const auto& s : plan.steps) {
    Step step;
    for (const auto& a : d.actions)
      if (a.name == s.action) step.action = &a;
    if (!step.action) {
      step.error = "unknown action '" + s.action + "'";
    } else if (s.args.size() != step.action->params.size()) {
      step.error = "action '" + step.action->name + "' takes " + std::to_string(step.action->params.size()) +
                   " argument(s), " + std::to_string(s.args.size()) + " given";
    } else {
      for (std::size_t i = 0; i < s.args.size() && step.error.empty(); ++i) {
        int o = p.find_object(s.args[i]);
        if (o < 0) step.error = "unknown object '" + s.args[i] + "'";
        else if (!d.fits(p.objects[o].types, step.action->params[i].types))
          step.error = "object '" + s.args[i] + "' does not have the type of parameter " + step.action->params[i].name;
        else step.binding.push_back(o);
      }
      if (step.error.empty() && !step_cost(p, *step.action, step.binding))
        step.error = "the problem gives no value for its cost term";
    }
    steps_.push_back(std::move(step));
  }
}

std::string PlanProgress::name_of(const GroundAtom& g) const {
  std::string s = "(" + (g[0] == pddl::kEquality ? std::string("=") : domain_.predicates[g[0]].name);
  for (std::size_t i = 1; i < g.size(); ++i) s += " " + problem_.objects[g[i]].name;
  return s + ")";
}

std::string PlanProgress::check(std::size_t k, const std::set<GroundAtom>& state) const {
  const Step& step = steps_.at(k);
  if (!step.error.empty()) return step.error;
  for (const auto& lit : step.action->precondition) {
    GroundAtom g = ground(lit.atom, step.binding);
    if (holds_in(state, g) == lit.negated)
      return "precondition " + std::string(lit.negated ? "(not " : "") + name_of(g) + (lit.negated ? ")" : "") +
             " does not hold";
  }
  return "";
}

void PlanProgress::apply(std::size_t k, std::set<GroundAtom>& state) const {
  const Step& step = steps_.at(k);
  if (!step.error.empty()) throw std::out_of_range("plan step " + std::to_string(k + 1) + ": " + step.error);
  for (const auto& a : step.action->del) state.erase(ground(a, step.binding));
  for (const auto& a : step.action->add) state.insert(ground(a, step.binding));
}

std::string PlanProgress::goal_missed(const std::set<GroundAtom>& state) const {
  for (const auto& lit : problem_.goal) {
    GroundAtom g = ground(lit.atom, {});
    if (holds_in(state, g) == lit.negated)
      return std::string(lit.negated ? "(not " : "") + name_of(g) + (lit.negated ? ")" : "") + " does not hold";
  }
  return "";
}

std::string PlanProgress::check(std::size_t k) const { return check(k, state_); }

void PlanProgress::apply(std::size_t k) {
  apply(k, state_);
  // Each cost is at most pddl::kMaxActionCost, so a plan would need 2^32 steps to overflow;
  // saturate rather than wrap if one ever does.
  if (__builtin_add_overflow(cost_, *step_cost(problem_, *steps_[k].action, steps_[k].binding), &cost_))
    cost_ = std::numeric_limits<std::int64_t>::max();
}

std::pair<int, std::string> PlanProgress::first_blocked(std::size_t k) const {
  std::set<GroundAtom> state = state_;
  for (std::size_t i = k; i < steps_.size(); ++i) {
    if (std::string why = check(i, state); !why.empty()) return {static_cast<int>(i), why};
    apply(i, state);
  }
  if (std::string why = goal_missed(state); !why.empty())
    return {static_cast<int>(steps_.size()), "the plan ends without reaching the goal: " + why};
  return {-1, ""};
}

bool PlanProgress::parse_fact(std::string_view fact, GroundAtom& out) const {
  if (fact.size() < 3 || fact.front() != '(' || fact.back() != ')') return false;
  fact = fact.substr(1, fact.size() - 2);
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < fact.size()) {
    while (i < fact.size() && fact[i] == ' ') ++i;
    std::size_t j = i;
    while (j < fact.size() && fact[j] != ' ') ++j;
    if (j > i) words.emplace_back(fact.substr(i, j - i));
    i = j;
  }
  if (words.empty()) return false;
  int pred = domain_.find_predicate(words[0]);
  if (pred < 0 || domain_.predicates[pred].params.size() != words.size() - 1) return false;
  out = {pred};
  for (std::size_t w = 1; w < words.size(); ++w) {
    int o = problem_.find_object(words[w]);
    if (o < 0) return false;
    out.push_back(o);
  }
  return true;
}

bool PlanProgress::set(std::string_view fact, bool holds) {
  GroundAtom g;
  if (!parse_fact(fact, g)) return false;
  if (holds) state_.insert(std::move(g));
  else state_.erase(g);
  return true;
}

std::vector<std::string> PlanProgress::facts() const {
  std::vector<std::string> out;
  out.reserve(state_.size());
  for (const GroundAtom& g : state_) out.push_back(name_of(g));
  std::sort(out.begin(), out.end());
  return out;
}

bool PlanProgress::holds(std::string_view fact) const {
  GroundAtom g;
  return parse_fact(fact, g) && state_.count(g) > 0;
}

Validation validate(const pddl::Domain& d, const pddl::Problem& p, const plan::Plan& plan) {
  Validation v;
  PlanProgress progress(d, p, plan);
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    if (std::string why = progress.check(k); !why.empty()) {
      v.failed_step = static_cast<int>(k);
      v.message = "step " + std::to_string(k + 1) + " (" + plan.steps[k].ground_name() + "): " + why;
      v.cost = progress.cost();
      return v;
    }
    progress.apply(k);
  }
  v.cost = progress.cost();
  if (auto [step, why] = progress.first_blocked(plan.steps.size()); step >= 0) {
    v.message = why;
    return v;
  }
  v.valid = true;
  v.message = "plan valid";
  return v;
}

}  // namespace midas::planner
