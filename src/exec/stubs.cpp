#include "exec/stubs.hpp"

#include <algorithm>
#include <map>
#include <optional>

namespace midas::exec {
namespace {

struct Usage {
  std::vector<std::string> params;   // every argument name used, in order of first use
  std::vector<ValueType> results;    // type of each variable stored into, and BOOLEAN per condition
};

Value default_of(ValueType t) {
  switch (t) {
    case ValueType::Integer: return std::int64_t{0};
    case ValueType::Boolean: return false;
    case ValueType::String: return std::string();
    case ValueType::Vector: return Vector{};
  }
  return false;
}

}  // namespace

std::vector<std::string> add_stub_handlers(const scenario::Scenario& scenario, HandlerRegistry& registry) {
  std::map<std::string, Usage> unknown;
  auto note = [&](const scenario::HandlerCall& c, bool condition) {
    if (registry.find(c.handler)) return;
    Usage& u = unknown[c.handler];
    for (const auto& a : c.args)
      if (std::find(u.params.begin(), u.params.end(), a.name) == u.params.end()) u.params.push_back(a.name);
    if (condition) u.results.push_back(ValueType::Boolean);
    if (!c.result.empty()) {
      std::string name = c.result.front() == '$' ? c.result.substr(1) : c.result;
      if (const scenario::Variable* v = scenario.find_variable(name)) u.results.push_back(v->type);
    }
  };
  auto visit = [&](const scenario::State& s) {
    for (const auto* list : {&s.on_entry, &s.on_do, &s.on_exit})
      for (const auto& c : *list) note(c, false);
    for (const auto& t : s.triggers) {
      if (t.kind == scenario::Trigger::Kind::Condition) note(t.condition, true);
      for (const auto& c : t.actions) note(c, false);
    }
  };
  for (const auto& seq : scenario.sequences) {
    for (const auto& s : seq.states) visit(s);
    if (seq.all_states) visit(*seq.all_states);
  }

  std::vector<std::string> added;
  for (const auto& entry : unknown) {
    const std::string& name = entry.first;
    const Usage& usage = entry.second;
    std::optional<ValueType> result;
    bool consistent = true;
    for (ValueType t : usage.results) {
      if (result && *result != t) consistent = false;
      result = t;
    }
    if (!consistent) continue;
    HandlerSpec spec;
    spec.name = name;
    for (const auto& p : usage.params) spec.params.push_back({p, TypeSpec::any(), Value(false), {}});
    if (result) spec.result = TypeSpec::of(*result);
    spec.summary = "stub: logs its call";
    Value returned = result ? default_of(*result) : Value(false);
    bool has_result = result.has_value();
    std::vector<std::string> params = usage.params;
    spec.fn = [name = name, params, returned, has_result](CallContext& ctx) {
      std::string text = name + "(";
      for (std::size_t i = 0; i < params.size(); ++i) text += (i ? ", " : "") + params[i] + "=" + value_text(ctx.arg(i));
      ctx.log(text + ")", "stub");
      if (has_result) ctx.set_result(returned);
    };
    try {
      registry.add(std::move(spec));
      added.push_back(name);
    } catch (const std::invalid_argument&) {
      // A name no call could spell correctly; loading reports it.
    }
  }
  return added;
}

}  // namespace midas::exec
