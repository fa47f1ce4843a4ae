#pragma once
// Plan + handler library -> scenario (the seed's section III.C): one state per ground action
// (one per stage of a multi-stage operator), named like the action ("move-mobile-base pt1 pt2
// ptrt rotrt abm"; a later stage adds " [NAME]"), chained in plan order from
// the INITIAL_STATE; the last action leads to the FINAL_STATE PlanCompleted, every failure event,
// failure condition and time-out to the FINAL_STATE PlanFailed; AllStates holds the library's
// emergency block; one agent runs the sequence.
#include <string>
#include <string_view>

#include "plan/plan.hpp"
#include "scenario/scenario.hpp"
#include "translate/handler_library.hpp"

namespace midas::translate {

// Throws InputError, and builds nothing, when the plan is empty, when operators of the plan have
// no description in the library (each missing one listed once, with the steps that use it), or
// when a step's arguments do not match the operator's parameters. `plan_file` names the plan in
// those messages.
scenario::Scenario translate(const plan::Plan& plan, const HandlerLibrary& library, const std::string& plan_file);

// The name of the state of each step: the ground action, with " #2", " #3"... added to the
// second and later occurrences of an action that the plan repeats.
std::vector<std::string> state_names(const plan::Plan& plan);

// The state of stage `index` (from 0) of a step whose first state is `step_state`: that name for
// the first stage, "<step_state> [NAME]" for a later one (its `name`, or "stage N" counting from
// 1). Ground actions hold no brackets, so no two states can share a name.
std::string stage_state_name(const std::string& step_state, const Stage& stage, std::size_t index);
// The step's state of any state of it: "move-mobile-base pt1 pt2 ... [arm]" -> "move-mobile-base pt1 pt2 ...".
std::string_view step_state(std::string_view state);

}  // namespace midas::translate
