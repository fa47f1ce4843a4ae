#pragma once
// Every source location of a scenario, in a fixed order, as line, column, line, column, ...:
// operator== leaves locations aside, so the tests and the fuzzer (fuzz/scenario_xml.cpp) compare
// these too when two readings must agree. No gtest here: the fuzzer includes it.
#include <vector>

#include "common/diagnostic.hpp"
#include "scenario/scenario.hpp"

namespace midas::testing {

namespace scenario_locations_detail {

inline void add(std::vector<int>& out, const SourceLocation& l) {
  out.push_back(l.line);
  out.push_back(l.column);
}

inline void add_state(std::vector<int>& out, const scenario::State& st) {
  add(out, st.where);
  for (const auto* calls : {&st.on_entry, &st.on_do, &st.on_exit})
    for (const auto& c : *calls) add(out, c.where);
  for (const auto& t : st.triggers) {
    add(out, t.where);
    add(out, t.next_state_where);
    add(out, t.condition.where);
    for (const auto& c : t.actions) add(out, c.where);
  }
}

}  // namespace scenario_locations_detail

inline std::vector<int> locations(const scenario::Scenario& s) {
  using scenario_locations_detail::add;
  using scenario_locations_detail::add_state;
  std::vector<int> out;
  for (const auto& v : s.variables) add(out, v.where);
  for (const auto& seq : s.sequences) {
    add(out, seq.where);
    if (seq.all_states) add_state(out, *seq.all_states);
    for (const auto& st : seq.states) add_state(out, st);
  }
  for (const auto& a : s.agents) add(out, a.where);
  return out;
}

}  // namespace midas::testing
