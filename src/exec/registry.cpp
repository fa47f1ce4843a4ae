#include "exec/registry.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace midas::exec {

std::string_view category_name(Category c) {
  switch (c) {
    case Category::OnEntry: return "ON_ENTRY";
    case Category::OnDo: return "ON_DO";
    case Category::OnExit: return "ON_EXIT";
    case Category::Condition: return "condition";
    case Category::Action: return "action";
  }
  return "?";
}

namespace {

std::string type_spec_text(const TypeSpec& t, const std::vector<Param>& params) {
  switch (t.kind) {
    case TypeSpec::Kind::Exact: return std::string(type_label(t.type));
    case TypeSpec::Kind::Any: return "ANY";
    case TypeSpec::Kind::SameAs:
      return t.param < params.size() ? "type of " + params[t.param].name : std::string("?");
  }
  return "?";
}

// A name a call can spell: no blanks and none of the characters of the call syntax.
bool is_plain_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    auto u = static_cast<unsigned char>(c);
    if (std::isspace(u) || u < 0x20 || c == '(' || c == ')' || c == ',' || c == '=' || c == '$' || c == '"')
      return false;
  }
  return true;
}

// Edits (insert, delete, replace, swap two neighbours) from a to b, ignoring letter case.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string signature_text(const HandlerSpec& h) {
  std::string out = h.name + "(";
  for (std::size_t i = 0; i < h.params.size(); ++i) {
    const Param& p = h.params[i];
    if (i) out += ", ";
    out += p.name + ": " + type_spec_text(p.type, h.params);
    if (p.default_value) out += " = " + value_text(*p.default_value);
    if (!p.words.empty()) {
      out += " {";
      for (std::size_t k = 0; k < p.words.size(); ++k) out += (k ? "|" : "") + p.words[k];
      out += "}";
    }
  }
  out += ")";
  if (h.result) out += " -> " + type_spec_text(*h.result, h.params);
  return out;
}

void HandlerRegistry::add(HandlerSpec spec) {
  auto refuse = [&](const std::string& why) {
    throw std::invalid_argument("handler '" + spec.name + "': " + why);
  };
  if (!is_plain_name(spec.name)) refuse("not a name a scenario can call");
  if (index_.count(spec.name)) refuse("registered twice");
  if (!spec.fn) refuse("no function");
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    const Param& p = spec.params[i];
    if (!is_plain_name(p.name)) refuse("parameter '" + p.name + "' is not a name a call can spell");
    for (std::size_t k = 0; k < i; ++k)
      if (spec.params[k].name == p.name) refuse("parameter '" + p.name + "' declared twice");
    if (p.type.kind == TypeSpec::Kind::SameAs &&
        (p.type.param >= spec.params.size() || spec.params[p.type.param].type.kind == TypeSpec::Kind::SameAs))
      refuse("parameter '" + p.name + "' takes its type from a parameter that does not exist or has no type of its own");
    if (p.default_value && p.type.kind == TypeSpec::Kind::Exact && scenario::type_of(*p.default_value) != p.type.type)
      refuse("default of parameter '" + p.name + "' is " + std::string(type_label(scenario::type_of(*p.default_value))) +
             ", not " + std::string(type_label(p.type.type)));
    if (!p.words.empty() && !(p.type.kind == TypeSpec::Kind::Exact && p.type.type == ValueType::String))
      refuse("parameter '" + p.name + "' lists words but is not a STRING");
  }
  if (spec.result) {
    if (spec.result->kind == TypeSpec::Kind::Any) refuse("a result must have a type known at load time");
    if (spec.result->kind == TypeSpec::Kind::SameAs && spec.result->param >= spec.params.size())
      refuse("result takes its type from a parameter that does not exist");
  }
  std::string name = spec.name;
  specs_.push_back(std::move(spec));
  index_.emplace(std::move(name), specs_.size() - 1);
}

void HandlerRegistry::throw_arity(const std::string& name, std::size_t names, std::size_t params) {
  throw std::invalid_argument("handler '" + name + "': " + std::to_string(names) + " parameter names for a function of " +
                              std::to_string(params) + " parameters");
}

const HandlerSpec* HandlerRegistry::find(std::string_view name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &specs_[it->second];
}

std::vector<const HandlerSpec*> HandlerRegistry::all() const {
  std::vector<const HandlerSpec*> out;
  for (const auto& s : specs_) out.push_back(&s);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->name < b->name; });
  return out;
}

std::vector<std::string> HandlerRegistry::similar(std::string_view name) const {
  std::vector<std::pair<std::size_t, std::string>> scored;
  std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, name.size() / 3));
  for (const auto& s : specs_) {
    std::size_t d = edit_distance(name, s.name);
    if (d <= limit) scored.emplace_back(d, s.name);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> out;
  for (auto& [d, n] : scored) {
    if (out.size() == 3) break;
    out.push_back(std::move(n));
  }
  return out;
}

}  // namespace midas::exec
