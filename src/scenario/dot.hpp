#pragma once
// A Graphviz view of a scenario, in the manner of IsenEdit (the seed's Figure 3): each state a
// box listing its handlers by category, transitions as arrows labelled with their event or
// [condition] and the actions they run, the initial state entered from a dot, final states
// doubly outlined, and AllStates apart in a dashed frame, its arrows dashed.
#include <string>

#include "scenario/scenario.hpp"

namespace midas::scenario {

std::string write_dot(const Scenario& scenario);

}  // namespace midas::scenario
