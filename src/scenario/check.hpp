#pragma once
// The rules every scenario obeys, whoever made it (the XML reader, the translator, a test):
// unique names, one initial state per sequence, transitions to states that exist, $references
// to declared variables, results stored only into variables, agents that start a real sequence.
#include <vector>

#include "common/diagnostic.hpp"
#include "scenario/scenario.hpp"

namespace midas::scenario {

// Every problem found, each at the location of the offending part (as recorded in the model),
// sorted by position. Empty when the scenario is sound.
std::vector<Diagnostic> check_scenario(const Scenario& scenario);

// Throws InputError with all problems when there are any.
void require_valid(const Scenario& scenario);

// Sorts diagnostics by file, line and column, keeping the order of equal positions.
void sort_diagnostics(std::vector<Diagnostic>& ds);

}  // namespace midas::scenario
