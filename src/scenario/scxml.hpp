#pragma once
// The scenario as a W3C SCXML state chart (https://www.w3.org/TR/scxml/) that a standard engine
// (Qt 6's QScxmlStateMachine, tests/scxml) runs as midas's executor does. docs/scenarios.md has
// the mapping; in short:
//   - datamodel "ecmascript"; each constant and variable is a <data> whose expr is its initial
//     value; one more <data>, `isen`, holds the executor's bookkeeping (the events of the tick,
//     whose turn it is, which trigger fired);
//   - a handler call is an ECMAScript call of a platform function, its arguments one object:
//     GripperRelease({GripperAction: 'SOPEN_GRIPPER_FULL'}); `$r = F(...)` is `r = F(...)`;
//   - ISEN events are SCXML external events of the same names, kept until the platform's next
//     external event `isen.tick`; the engine's own events (done.state.*, error.*) are never
//     taken for them;
//   - each agent is a compound state holding its run (a compound state: AllStates' ON_ENTRY and
//     ON_EXIT, AllStates' transitions, then the sequence's states) and a <final> it reaches when
//     it ends; the agents are the regions of one <parallel>;
//   - at each tick the agents step one after the other, by priority: an eventless transition of
//     the run runs AllStates' ON_DO and tries its triggers in order (an <if> chain), then one of
//     the current state does the same for it; the trigger that fires runs its actions there,
//     before any ON_EXIT, and its transition is taken by an eventless transition guarded by
//     `isen.fired`;
//   - a FINAL_STATE is a <final>: entering it ends the agent (ON_EXIT, then AllStates' ON_EXIT).
// State names become ids (characters not allowed in an id turn into '_'); the original name is
// kept in the attribute isen:name (namespace urn:midas:isen).
#include <string>

#include "scenario/scenario.hpp"

namespace midas::scenario {

inline constexpr const char* kScxmlNamespace = "http://www.w3.org/2005/07/scxml";
inline constexpr const char* kIsenScxmlNamespace = "urn:midas:isen";
// The external event the platform sends at every time step of the executor.
inline constexpr const char* kScxmlTickEvent = "isen.tick";

// Throws InputError when an event trigger waits for kScxmlTickEvent, which the chart would take
// for the tick.
std::string write_scxml(const Scenario& scenario);

// The ECMAScript text of a call, as write_scxml writes it (without the final ';').
std::string ecmascript_call(const HandlerCall& call);

}  // namespace midas::scenario
