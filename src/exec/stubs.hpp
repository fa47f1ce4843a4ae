#pragma once
// Stand-ins for the handlers a scenario calls that the registry does not know, so that the
// structure of a scenario (states, triggers, events) can be run before its robot exists:
// `midas exec --stub-unknown`. A stub logs its call and does nothing else; as a condition it
// never holds (an emergency catcher stays quiet, a state leaves on its events or its time-out);
// when a call stores its result, it returns the default value of the variable's type (0, false,
// "", ()).
#include <string>
#include <vector>

#include "exec/registry.hpp"
#include "scenario/scenario.hpp"

namespace midas::exec {

// Registers a stub for every unknown handler name that can have one, and returns their names.
// A name used both as a condition and to store a non-BOOLEAN, or to store into variables of two
// types, gets no stub: loading then reports it as unknown.
std::vector<std::string> add_stub_handlers(const scenario::Scenario& scenario, HandlerRegistry& registry);

}  // namespace midas::exec
