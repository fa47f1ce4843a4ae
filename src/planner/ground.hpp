#pragma once
// Grounding by reachability: a relaxed exploration from the initial state instantiates only the
// operators whose positive preconditions can all become true (never the cross product of parameter
// domains). Static facts are evaluated and dropped; operators and facts that cannot affect the
// goal are pruned by a backward relevance analysis.
#include <cstddef>

#include "pddl/ast.hpp"
#include "planner/task.hpp"

namespace midas::planner {

struct GroundStats {
  std::size_t reachable_facts = 0;     // facts found by the relaxed exploration, static ones included
  std::size_t reachable_operators = 0; // ground operators found by it
  std::size_t relevant_operators = 0;  // kept after relevance pruning
};

// Throws InputError when an operator's cost term has no value in the problem's init.
Task ground(const pddl::Domain& domain, const pddl::Problem& problem, GroundStats* stats = nullptr);

}  // namespace midas::planner
