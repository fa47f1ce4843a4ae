#include "scenario/scenario.hpp"

namespace midas::scenario {

ValueType type_of(const Value& v) {
  switch (v.index()) {
    case 0: return ValueType::Integer;
    case 1: return ValueType::Boolean;
    case 2: return ValueType::String;
    default: return ValueType::Vector;
  }
}

const State* Sequence::find(const std::string& state) const {
  if (all_states && state == all_states->name) return &*all_states;
  for (const auto& s : states)
    if (s.name == state) return &s;
  return nullptr;
}

const State* Sequence::initial() const {
  for (const auto& s : states)
    if (s.kind == StateKind::Initial) return &s;
  return nullptr;
}

const Sequence* Scenario::find_sequence(const std::string& n) const {
  for (const auto& s : sequences)
    if (s.name == n) return &s;
  return nullptr;
}

const Variable* Scenario::find_variable(const std::string& n) const {
  for (const auto& v : variables)
    if (v.name == n) return &v;
  return nullptr;
}

}  // namespace midas::scenario
