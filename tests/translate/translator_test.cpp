// The translator: the SAM plan of the seed's Table 2 against a golden scenario, the chain of
// states, failures and time-outs, and plans it refuses.
#include <gtest/gtest.h>

#include <cstdlib>

#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "scenario/check.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/isen_xml.hpp"
#include "translate/translator.hpp"

namespace midas::translate {
namespace {

using scenario::StateKind;
using scenario::Trigger;

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";
const std::string kGolden = std::string(MIDAS_SOURCE_DIR) + "/tests/data/sam-table2-scenario.xml";

HandlerLibrary sam_library() { return read_handler_library(read_file(kSam + "handlers.yaml"), "handlers.yaml"); }
plan::Plan table2() { return plan::read_plan(read_file(kSam + "plan-table2.txt"), "plan-table2.txt"); }

TEST(Translator, SamPlanGivesTheGoldenScenario) {
  std::string xml = scenario::write_isen_xml(translate(table2(), sam_library(), "plan-table2.txt"));
  // MIDAS_UPDATE_GOLDEN=1 rewrites the golden file after an intended change; review its diff.
  if (std::getenv("MIDAS_UPDATE_GOLDEN")) write_file_atomically(kGolden, xml);
  EXPECT_EQ(xml, read_file(kGolden));
}

TEST(Translator, OneStatePerActionChainedInPlanOrder) {
  plan::Plan plan = table2();
  HandlerLibrary lib = sam_library();
  Translation t = translate_plan(plan, lib, "plan-table2.txt");
  const scenario::Scenario& s = t.scenario;
  EXPECT_TRUE(scenario::check_scenario(s).empty());
  EXPECT_EQ(s.name, "sam scenario");
  ASSERT_EQ(t.steps.size(), plan.steps.size());
  ASSERT_EQ(s.sequences.size(), 1u);
  const auto& seq = s.sequences[0];
  EXPECT_EQ(seq.name, "Collection1");
  // One state per stage of each step's operator, the step's first under the step's own name.
  std::vector<std::string> names = state_names(plan);
  std::size_t states = 0;
  for (const auto& step : plan.steps) states += lib.find(step.action)->stages.size();
  EXPECT_GT(states, plan.steps.size());  // arm-position-in-front-of-object has two
  ASSERT_EQ(seq.states.size(), states + 2);
  std::size_t at = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    std::size_t stages = lib.find(plan.steps[i].action)->stages.size();
    for (std::size_t k = 0; k < stages; ++k, ++at) {
      const auto& st = seq.states[at];
      EXPECT_EQ(st.name, k == 0 ? names[i] : names[i] + " [" + lib.find(plan.steps[i].action)->stages[k].name + "]");
      EXPECT_EQ(t.steps.step_of(st.name), i);
      EXPECT_EQ(t.steps.states(i).at(k), st.name);
      EXPECT_EQ(st.kind, at == 0 ? StateKind::Initial : StateKind::Normal);
      ASSERT_FALSE(st.triggers.empty());
      // The completion event leads to the next stage, the next action, or PlanCompleted after the last.
      EXPECT_EQ(st.triggers[0].kind, Trigger::Kind::Event);
      std::string next = k + 1 < stages ? seq.states[at + 1].name
                         : i + 1 < plan.steps.size() ? names[i + 1]
                                                     : std::string(kCompletedState);
      EXPECT_EQ(st.triggers[0].next_state, next);
      // Every other trigger is a failure or a time-out.
      for (std::size_t t = 1; t < st.triggers.size(); ++t) EXPECT_EQ(st.triggers[t].next_state, kFailedState);
      EXPECT_EQ(st.triggers.back().kind, Trigger::Kind::Condition);
      EXPECT_EQ(st.triggers.back().condition.handler, kTimeoutHandler);
    }
  }
  EXPECT_EQ(seq.states[0].name, "arm-position-for-transportation ptr3 rotr3 ptrt rotrt");
  EXPECT_EQ(seq.states[1].name, "move-mobile-base pt1 pt2 ptrt rotrt abm");
  ASSERT_NE(seq.find("arm-position-in-front-of-object migralgine ptr1 rotr1 ptr2 rotr2 [arm]"), nullptr);
  EXPECT_EQ(seq.states[states].name, kCompletedState);
  EXPECT_EQ(seq.states[states].kind, StateKind::Final);
  EXPECT_EQ(seq.states[states + 1].name, kFailedState);
  EXPECT_EQ(seq.states[states + 1].kind, StateKind::Final);
  ASSERT_TRUE(seq.all_states.has_value());
  EXPECT_EQ(seq.all_states->triggers.size(), 2u);
  ASSERT_EQ(s.agents.size(), 1u);
  EXPECT_EQ(s.agents[0].name, "Automate1");
  EXPECT_EQ(s.agents[0].start_sequence, "Collection1");
}

TEST(Translator, FillsTheGroundArgumentsIntoTheCalls) {
  scenario::Scenario s = translate(table2(), sam_library(), "plan-table2.txt");
  const auto& seq = s.sequences[0];
  const auto* move = seq.find("move-mobile-base pt1 pt2 ptrt rotrt abm");
  ASSERT_NE(move, nullptr);
  EXPECT_EQ(move->note, "drive from pt1 to pt2");
  EXPECT_EQ(scenario::print_handler_call(move->on_entry[1]), "CommandBaseMoveTo(Target=pt2, Heading=abm)");
  const auto* drop = seq.find("drop-object migralgine pt5 abm ptrd rotrd");
  ASSERT_NE(drop, nullptr);
  EXPECT_EQ(scenario::print_handler_call(drop->triggers[0].actions[0]),
            "DisplayMessage(Message=\"I have put the migralgine down here\", Type=$HIGH)");
  const auto* blind = seq.find("blindly-move-gripper-towards-object migralgine ptr2 rotr2 pt2 abm");
  ASSERT_NE(blind, nullptr);
  EXPECT_EQ(scenario::print_handler_call(blind->on_entry[0]),
            "CommandArmMoveUntilBarrier(Object=migralgine, MaxDistance=$barrier_stroke)");
  EXPECT_EQ(blind->triggers[0].event, "Manus_OpticalBarrierCrossed");
}

TEST(Translator, TheScenarioReadsBackFromItsXml) {
  scenario::Scenario s = translate(table2(), sam_library(), "plan-table2.txt");
  EXPECT_EQ(scenario::read_isen_xml(scenario::write_isen_xml(s), "sam.xml"), s);
}

const char* kSmallLibrary = R"(
operators:
  go:
    parameters: ?from ?to
    note: from ?from to ?to (not ?tox)
    on_entry:
      - Go(To=?to, Text="?from->?to")
    completion_event: Arrived
    completion_condition: IsThere(Place=?to)
    on_completion:
      - Log(Text="at ?to")
    failure_events: [Blocked, Lost]
    failure_conditions:
      - Stuck()
    on_failure:
      - Stop()
  wait:
    completion_event: Done
)";

TEST(Translator, CompletionFailureAndTimeoutTriggersInOrder) {
  HandlerLibrary lib = read_handler_library(kSmallLibrary, "small.yaml");
  plan::Plan plan = plan::read_plan("(go a b)\n(wait)\n", "p.txt");
  scenario::Scenario s = translate(plan, lib, "p.txt");
  const auto& go = s.sequences[0].states[0];
  EXPECT_EQ(go.note, "from a to b (not ?tox)");
  EXPECT_EQ(scenario::print_handler_call(go.on_entry[0]), "Go(To=b, Text=\"a->b\")");
  ASSERT_EQ(go.triggers.size(), 5u);
  EXPECT_EQ(go.triggers[0].event, "Arrived");
  EXPECT_EQ(go.triggers[0].next_state, "wait");
  EXPECT_EQ(scenario::print_handler_call(go.triggers[0].actions[0]), "Log(Text=\"at b\")");
  EXPECT_EQ(scenario::print_handler_call(go.triggers[1].condition), "IsThere(Place=b)");
  EXPECT_EQ(go.triggers[1].next_state, "wait");
  EXPECT_EQ(go.triggers[2].event, "Blocked");
  EXPECT_EQ(go.triggers[2].next_state, kFailedState);
  EXPECT_EQ(go.triggers[2].note, "failed: Blocked");
  EXPECT_EQ(go.triggers[2].actions[0].handler, "Stop");
  EXPECT_EQ(go.triggers[3].event, "Lost");
  EXPECT_EQ(go.triggers[4].condition.handler, "Stuck");
  const auto& wait = s.sequences[0].states[1];
  ASSERT_EQ(wait.triggers.size(), 1u);  // no failure, no time-out declared
  EXPECT_EQ(wait.triggers[0].next_state, kCompletedState);
  ASSERT_TRUE(s.sequences[0].all_states.has_value());  // always there, empty here
  EXPECT_TRUE(s.sequences[0].all_states->triggers.empty());
  EXPECT_EQ(s.sequences[0].name, "Plan");
  EXPECT_EQ(s.agents[0].name, "Robot");
}

TEST(Translator, RepeatedActionsGetNumberedStates) {
  HandlerLibrary lib = read_handler_library(kSmallLibrary, "small.yaml");
  plan::Plan plan = plan::read_plan("(go a b)\n(go b a)\n(go a b)\n(wait)\n(wait)\n", "p.txt");
  scenario::Scenario s = translate(plan, lib, "p.txt");
  const auto& st = s.sequences[0].states;
  EXPECT_EQ(st[0].name, "go a b");
  EXPECT_EQ(st[2].name, "go a b #2");
  EXPECT_EQ(st[4].name, "wait #2");
  EXPECT_EQ(st[1].triggers[0].next_state, "go a b #2");
  EXPECT_TRUE(scenario::check_scenario(s).empty());
}

const char* kStagedLibrary = R"(
operators:
  fetch:
    parameters: ?o ?p
    note: fetch the ?o
    stages:
      - name: closer
        note: drive closer to the ?o
        on_entry:
          - Approach(Object=?o)
        completion_event: Near
        failure_events: Far
        on_failure:
          - StopBase()
        timeout: 90
      - on_entry:
          - Reach(Pose=?p)
        completion_condition: Holds(Object=?o)
        failure_events: [Missed, Slipped]
        failure_conditions:
          - Jammed()
        timeout: 30
      - name: lift
        on_entry:
          - Lift()
        completion_event: Lifted
  wait:
    completion_event: Done
)";

TEST(Translator, AnOperatorOfSeveralStagesGivesConsecutiveStates) {
  HandlerLibrary lib = read_handler_library(kStagedLibrary, "staged.yaml");
  plan::Plan plan = plan::read_plan("(fetch book p7)\n(wait)\n(fetch book p7)\n", "p.txt");
  Translation t = translate_plan(plan, lib, "p.txt");
  const scenario::Scenario& s = t.scenario;
  EXPECT_TRUE(scenario::check_scenario(s).empty());
  const auto& st = s.sequences[0].states;
  ASSERT_EQ(st.size(), 3u + 1u + 3u + 2u);
  // The first state of each step keeps the name state_names gives it.
  EXPECT_EQ(state_names(plan), (std::vector<std::string>{"fetch book p7", "wait", "fetch book p7 #2"}));
  EXPECT_EQ(st[0].name, "fetch book p7");
  EXPECT_EQ(st[1].name, "fetch book p7 [stage 2]");
  EXPECT_EQ(st[2].name, "fetch book p7 [lift]");
  EXPECT_EQ(st[3].name, "wait");
  EXPECT_EQ(st[4].name, "fetch book p7 #2");
  EXPECT_EQ(st[5].name, "fetch book p7 #2 [stage 2]");
  EXPECT_EQ(st[6].name, "fetch book p7 #2 [lift]");
  // The step map tells the repeated action's states from the first occurrence's: each state
  // belongs to its own step, whatever the names look like.
  ASSERT_EQ(t.steps.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(t.steps.step_of(st[i].name), 0u) << st[i].name;
  EXPECT_EQ(t.steps.step_of("wait"), 1u);
  for (std::size_t i = 4; i < 7; ++i) EXPECT_EQ(t.steps.step_of(st[i].name), 2u) << st[i].name;
  EXPECT_EQ(t.steps.first_state(2), "fetch book p7 #2");
  EXPECT_EQ(t.steps.states(2).size(), 3u);
  EXPECT_EQ(t.steps.step_of(kCompletedState), std::nullopt);
  EXPECT_EQ(t.steps.step_of(kFailedState), std::nullopt);
  EXPECT_EQ(t.steps.step_of(scenario::kAllStates), std::nullopt);
  EXPECT_EQ(st[0].kind, StateKind::Initial);
  EXPECT_EQ(st[1].kind, StateKind::Normal);
  // Notes: the stage's own, else the operator's.
  EXPECT_EQ(st[0].note, "drive closer to the book");
  EXPECT_EQ(st[1].note, "fetch the book");
  EXPECT_EQ(scenario::print_handler_call(st[0].on_entry[0]), "Approach(Object=book)");
  EXPECT_EQ(scenario::print_handler_call(st[1].on_entry[0]), "Reach(Pose=p7)");
  // Stage 1: completes to stage 2; its failure and its time-out lead to PlanFailed, with its on_failure.
  ASSERT_EQ(st[0].triggers.size(), 3u);
  EXPECT_EQ(st[0].triggers[0].event, "Near");
  EXPECT_EQ(st[0].triggers[0].next_state, "fetch book p7 [stage 2]");
  EXPECT_EQ(st[0].triggers[1].event, "Far");
  EXPECT_EQ(st[0].triggers[1].next_state, kFailedState);
  EXPECT_EQ(st[0].triggers[1].actions[0].handler, "StopBase");
  EXPECT_EQ(scenario::print_handler_call(st[0].triggers[2].condition), "ElapsedInState(Seconds=90)");
  EXPECT_EQ(st[0].triggers[2].next_state, kFailedState);
  EXPECT_EQ(st[0].triggers[2].actions[0].handler, "StopBase");
  // Stage 2: a completion condition to stage 3; two failure events, a failure condition, a time-out.
  ASSERT_EQ(st[1].triggers.size(), 5u);
  EXPECT_EQ(scenario::print_handler_call(st[1].triggers[0].condition), "Holds(Object=book)");
  EXPECT_EQ(st[1].triggers[0].next_state, "fetch book p7 [lift]");
  for (std::size_t t = 1; t < 5; ++t) EXPECT_EQ(st[1].triggers[t].next_state, kFailedState) << t;
  EXPECT_EQ(st[1].triggers[1].event, "Missed");
  EXPECT_EQ(st[1].triggers[2].event, "Slipped");
  EXPECT_EQ(st[1].triggers[3].condition.handler, "Jammed");
  EXPECT_EQ(scenario::print_handler_call(st[1].triggers[4].condition), "ElapsedInState(Seconds=30)");
  // Stage 3 (no failure, no time-out) completes to the next step; the last step's to PlanCompleted.
  ASSERT_EQ(st[2].triggers.size(), 1u);
  EXPECT_EQ(st[2].triggers[0].next_state, "wait");
  EXPECT_EQ(st[3].triggers[0].next_state, "fetch book p7 #2");
  EXPECT_EQ(st[6].triggers[0].next_state, kCompletedState);
  // It reads back from its XML.
  EXPECT_EQ(scenario::read_isen_xml(scenario::write_isen_xml(s), "staged.xml"), s);
}

TEST(Translator, ListsEveryMissingOperatorOnce) {
  HandlerLibrary lib = read_handler_library(kSmallLibrary, "small.yaml");
  plan::Plan plan = plan::read_plan("(fly a b)\n(go a b)\n(swim b)\n(fly b c)\n(wait)\n", "p.txt");
  try {
    translate(plan, lib, "p.txt");
    FAIL() << "translated a plan with unknown operators";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].where.file, "p.txt");
    EXPECT_EQ(e.diagnostics()[0].message, "operator 'fly' (used by steps 0, 3) has no handlers in small.yaml");
    EXPECT_EQ(e.diagnostics()[1].message, "operator 'swim' (used by step 2) has no handlers in small.yaml");
  }
}

TEST(Translator, SamLibraryMissingAnOperator) {
  std::string yaml = read_file(kSam + "handlers.yaml");
  std::size_t at = yaml.find("  open-clamp:");
  std::size_t end = yaml.find("\n\n", at);
  yaml.erase(at, end - at + 1);
  HandlerLibrary lib = read_handler_library(yaml, "handlers.yaml");
  EXPECT_EQ(lib.operators.size(), 15u);
  try {
    translate(table2(), lib, "plan-table2.txt");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].message, "operator 'open-clamp' (used by step 5) has no handlers in handlers.yaml");
  }
}

TEST(Translator, RefusesWrongArityAndEmptyPlans) {
  HandlerLibrary lib = read_handler_library(kSmallLibrary, "small.yaml");
  try {
    translate(plan::read_plan("(go a)\n(wait x)\n", "p.txt"), lib, "p.txt");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    EXPECT_NE(e.diagnostics()[0].message.find("step 0 (go a) has 1 argument, but small.yaml:3 describes go with 2 parameters"),
              std::string::npos)
        << e.diagnostics()[0].message;
    EXPECT_NE(e.diagnostics()[1].message.find("step 1 (wait x) has 1 argument"), std::string::npos);
  }
  EXPECT_THROW(translate(plan::Plan{}, lib, "p.txt"), InputError);
}

TEST(Translator, LibraryMistakesSurfaceAtTheirLibraryLine) {
  HandlerLibrary lib = read_handler_library("operators:\n  wait:\n    on_entry:\n      - Show(Level=$NOPE)\n"
                                            "    completion_event: Done\n",
                                            "lib.yaml");
  try {
    translate(plan::read_plan("(wait)\n", "p.txt"), lib, "p.txt");
    FAIL();
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.file, "lib.yaml");
    EXPECT_EQ(e.diagnostics()[0].where.line, 4);
    EXPECT_NE(e.diagnostics()[0].message.find("$NOPE"), std::string::npos);
  }
}

}  // namespace
}  // namespace midas::translate
