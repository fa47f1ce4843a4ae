// Loading refuses, before anything runs, every call the registry cannot honour, and lists every
// problem at once; each message names the state, the handler and the argument.
#include <gtest/gtest.h>

#include "builder.hpp"
#include "exec/compiled.hpp"
#include "exec/stubs.hpp"

namespace {

using namespace exec_test;
using midas::Diagnostic;
using midas::exec::check;
using midas::exec::compile;
using midas::exec::HandlerRegistry;
using midas::exec::ParamName;

class Load : public ::testing::Test {
 protected:
  Load() {
    registry.add("Move", {"x", {"y", Value(std::int64_t{0})}}, [](std::int64_t, std::int64_t) {});
    registry.add("Probe", {"target"}, [](const std::string&) { return true; });
    registry.add("Count", {}, [] { return std::int64_t{1}; });
    registry.add("Grip", {ParamName("action").one_of({"OPEN", "CLOSE"})}, [](const std::string&) {});
    b.variable("count", Value(std::int64_t{0}))
        .variable("limit", Value(std::int64_t{3}), true)
        .variable("name", Value(std::string("robot")))
        .variable("found", Value(false));
    b.sequence("Main");
    b.state("A", StateKind::Initial).on_condition(call("True"), "B");
    b.state("B", StateKind::Final);
    b.agent("Robot", "Main");
  }

  // The one problem the scenario has; fails the test when there are none or several.
  std::string only_problem() {
    auto ds = check(b.scenario(), registry);
    EXPECT_EQ(ds.size(), 1u) << all(ds);
    return ds.empty() ? std::string() : ds.front().message;
  }
  static std::string all(const std::vector<Diagnostic>& ds) {
    std::string out;
    for (const auto& d : ds) out += d.message + "\n";
    return out;
  }

  HandlerRegistry registry = HandlerRegistry::with_builtins();
  Builder b;
};

TEST_F(Load, AcceptsASoundScenario) {
  b.edit("A").entry(call("Move", {lit("x", 3)})).entry(call("Count", {}, "count"));
  EXPECT_TRUE(check(b.scenario(), registry).empty()) << all(check(b.scenario(), registry));
  EXPECT_NO_THROW(compile(b.scenario(), registry));
}

TEST_F(Load, RefusesAnUnknownHandlerAndSuggestsANearOne) {
  b.edit("A").entry(call("Mvoe", {lit("x", 1)}));
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', ON_ENTRY handler 'Mvoe': unknown handler"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'Move'"), std::string::npos) << m;
}

TEST_F(Load, RefusesAMissingArgument) {
  b.edit("A").does(call("Move", {lit("y", 1)}));
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', ON_DO handler 'Move': missing argument 'x'"), std::string::npos) << m;
}

TEST_F(Load, RefusesAnUnknownArgument) {
  b.edit("A").exit(call("Move", {lit("x", 1), lit("z", 2)}));
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', ON_EXIT handler 'Move': unknown argument 'z'"), std::string::npos) << m;
}

TEST_F(Load, RefusesAnArgumentGivenTwice) {
  b.edit("A").entry(call("Move", {lit("x", 1), lit("x", 2)}));
  EXPECT_NE(only_problem().find("argument 'x' given twice"), std::string::npos);
}

TEST_F(Load, RefusesALiteralOfTheWrongType) {
  b.edit("A").entry(call("Move", {lit("x", "three")}));
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', ON_ENTRY handler 'Move': argument 'x' expects INTEGER, got \"three\" (STRING)"),
            std::string::npos)
      << m;
}

TEST_F(Load, RefusesAVariableOfTheWrongType) {
  b.edit("A").entry(call("Move", {var("x", "name")}));
  std::string m = only_problem();
  EXPECT_NE(m.find("argument 'x' expects INTEGER, got $name (STRING)"), std::string::npos) << m;
}

TEST_F(Load, RefusesAWordWhereAnotherTypeIsExpected) {
  b.edit("A").entry(call("Move", {word("x", "limit")}));
  std::string m = only_problem();
  EXPECT_NE(m.find("expects INTEGER, got the word limit (STRING); did you mean $limit?"), std::string::npos) << m;
}

TEST_F(Load, RefusesAWordOutsideTheDeclaredOnes) {
  b.edit("A").entry(call("Grip", {word("action", "SQUEEZE")}));
  std::string m = only_problem();
  EXPECT_NE(m.find("argument 'action' does not accept SQUEEZE (one of: OPEN, CLOSE)"), std::string::npos) << m;
  b.edit("A").get().on_entry.clear();
  b.edit("A").entry(call("Grip", {word("action", "OPEN")}));
  EXPECT_TRUE(check(b.scenario(), registry).empty());
}

TEST_F(Load, RefusesAnUnknownVariable) {
  b.edit("A").entry(call("Move", {var("x", "speed")}));
  std::string m = only_problem();
  EXPECT_NE(m.find("argument 'x' uses unknown variable $speed"), std::string::npos) << m;
}

TEST_F(Load, RefusesStoringIntoAConstant) {
  b.edit("A").entry(call("Count", {}, "limit"));
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', ON_ENTRY handler 'Count': result stored into constant $limit"), std::string::npos) << m;
}

TEST_F(Load, RefusesStoringIntoAnUnknownVariable) {
  b.edit("A").entry(call("Count", {}, "total"));
  EXPECT_NE(only_problem().find("result stored into unknown variable $total"), std::string::npos);
}

TEST_F(Load, RefusesStoringAResultOfTheWrongType) {
  b.edit("A").entry(call("Count", {}, "found"));
  std::string m = only_problem();
  EXPECT_NE(m.find("result is INTEGER but variable $found is BOOLEAN"), std::string::npos) << m;
  // Set takes the type of its argument.
  b.edit("A").get().on_entry.clear();
  b.edit("A").entry(call("Set", {lit("Value", "text")}, "count"));
  EXPECT_NE(only_problem().find("result is STRING but variable $count is INTEGER"), std::string::npos);
}

TEST_F(Load, RefusesStoringTheResultOfAHandlerThatReturnsNothing) {
  b.edit("A").entry(call("Move", {lit("x", 1)}, "count"));
  EXPECT_NE(only_problem().find("the handler returns nothing, so nothing can be stored into $count"),
            std::string::npos);
}

TEST_F(Load, RefusesAConditionThatIsNotBoolean) {
  b.edit("A").on_condition(call("Count"), "B");
  std::string m = only_problem();
  EXPECT_NE(m.find("state 'A', condition 'Count': a condition must return BOOLEAN, and this handler returns INTEGER"),
            std::string::npos)
      << m;
  b.edit("A").get().triggers.back().condition = call("Move", {lit("x", 1)});
  EXPECT_NE(only_problem().find("returns nothing"), std::string::npos);
}

TEST_F(Load, RefusesArgumentsThatMustShareAType) {
  b.edit("A").on_condition(call("Equal", {lit("A", 1), lit("B", "one")}), "B");
  std::string m = only_problem();
  EXPECT_NE(m.find("argument 'B' must have the type of argument 'A' (INTEGER), not STRING"), std::string::npos) << m;
}

TEST_F(Load, RefusesATransitionToAnUnknownState) {
  b.edit("A").on_event("Go", "Nowhere");
  EXPECT_NE(only_problem().find("state 'A': transition to unknown state 'Nowhere'"), std::string::npos);
}

TEST_F(Load, RefusesATransitionToAllStates) {
  b.edit("A").on_event("Go", "AllStates");
  EXPECT_NE(only_problem().find("a transition cannot lead to AllStates"), std::string::npos);
}

TEST_F(Load, RefusesASequenceWithoutOrWithTwoInitialStates) {
  b.edit("A").get().kind = StateKind::Normal;
  EXPECT_NE(only_problem().find("sequence 'Main' has no INITIAL_STATE"), std::string::npos);
  b.edit("A").get().kind = StateKind::Initial;
  b.edit("B").get().kind = StateKind::Initial;
  EXPECT_NE(only_problem().find("has a second INITIAL_STATE 'B'"), std::string::npos);
}

TEST_F(Load, RefusesAStateDeclaredTwice) {
  b.state("B", StateKind::Normal);
  EXPECT_NE(only_problem().find("state 'B' declared twice"), std::string::npos);
}

TEST_F(Load, RefusesAgentsWithoutSequenceOrNoAgentAtAll) {
  b.agent("Other", "Missing");
  EXPECT_NE(only_problem().find("agent 'Other' starts unknown sequence 'Missing'"), std::string::npos);
  b.scenario().agents.clear();
  EXPECT_NE(only_problem().find("declares no agent"), std::string::npos);
}

TEST_F(Load, RefusesAVariableWhoseContentsDoNotFitItsType) {
  b.scenario().variables[0].initial = Value(true);
  EXPECT_NE(only_problem().find("variable 'count' is declared INTEGER but its initial contents true are BOOLEAN"),
            std::string::npos);
}

TEST_F(Load, RefusesAVariableDeclaredTwice) {
  b.variable("count", Value(std::int64_t{1}));
  EXPECT_NE(only_problem().find("variable 'count' declared twice"), std::string::npos);
}

TEST_F(Load, ChecksAllStatesAndActionsToo) {
  b.all_states().does(call("Nope"));
  b.edit("A").on_event("Go", "B", {call("Move", {lit("x", true)})});
  auto ds = check(b.scenario(), registry);
  ASSERT_EQ(ds.size(), 2u) << all(ds);
  EXPECT_NE(all(ds).find("state 'A', action 'Move': argument 'x' expects INTEGER, got true (BOOLEAN)"),
            std::string::npos)
      << all(ds);
  EXPECT_NE(all(ds).find("state 'AllStates', ON_DO handler 'Nope': unknown handler"), std::string::npos) << all(ds);
}

TEST_F(Load, ListsEveryProblemAtOnceWithItsLocation) {
  b.edit("A").entry(call("Mvoe", {}, "", 21)).entry(call("Move", {lit("x", "a")}, "", 22));
  b.edit("B").entry(call("Count", {}, "limit", 30));
  b.edit("A").on_event("Go", "Elsewhere");
  try {
    compile(b.scenario(), registry);
    FAIL() << "compile accepted a scenario with four problems";
  } catch (const midas::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 4u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].where.line, 21);
    EXPECT_EQ(e.diagnostics()[1].where.line, 22);
    std::string text = e.what();
    EXPECT_NE(text.find("test.xml:21:5: error: state 'A', ON_ENTRY handler 'Mvoe': unknown handler"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("test.xml:22:5: error:"), std::string::npos) << text;
    EXPECT_NE(text.find("test.xml:30:5: error: state 'B'"), std::string::npos) << text;
    EXPECT_NE(text.find("unknown state 'Elsewhere'"), std::string::npos) << text;
  }
}

TEST_F(Load, CompilesNamesToIndices) {
  b.edit("A").entry(call("Move", {var("x", "limit")})).on_event("Go", "B");
  auto c = compile(b.scenario(), registry);
  ASSERT_EQ(c.states.size(), 2u);
  EXPECT_EQ(c.sequences[0].initial, 0u);
  EXPECT_NE(c.find_event("Go"), midas::exec::kNone);
  EXPECT_EQ(c.find_event("Stop"), midas::exec::kNone);
  const auto& entry = c.calls[c.states[0].on_entry.first];
  ASSERT_EQ(entry.args.count, 2u);                 // x, and y from its default
  EXPECT_TRUE(c.args[entry.args.first].variable);  // x reads $limit
  EXPECT_FALSE(c.args[entry.args.first + 1].variable);
  EXPECT_EQ(c.literals[c.args[entry.args.first + 1].index], Value(std::int64_t{0}));
}

}  // namespace

namespace {

TEST(Stubs, StandInForUnknownHandlersThatCanHaveOne) {
  Builder b;
  b.variable("n", Value(std::int64_t{5}));
  b.sequence("Main");
  b.state("A", StateKind::Initial)
      .entry(call("Grab", {lit("x", 1), word("mode", "FIRM")}))
      .entry(call("Grab", {lit("y", 2)}))
      .entry(call("Measure", {}, "n"))
      .on_condition(call("Probe"), "X")
      .on_condition(call("Mixed"), "X")
      .on_condition(call("WaitFor", {lit("Milliseconds", 20)}), "Y");
  b.state("B").entry(call("Mixed", {}, "n"));
  b.state("X", StateKind::Final);
  b.state("Y", StateKind::Final);
  b.agent("Robot", "Main");
  HandlerRegistry registry = HandlerRegistry::with_builtins();
  auto added = midas::exec::add_stub_handlers(b.scenario(), registry);
  EXPECT_EQ(added, (std::vector<std::string>{"Grab", "Measure", "Probe"}));  // Mixed: BOOLEAN and INTEGER
  EXPECT_EQ(midas::exec::signature_text(*registry.find("Grab")), "Grab(x: ANY = false, mode: ANY = false, y: ANY = false)");
  auto ds = check(b.scenario(), registry);
  ASSERT_EQ(ds.size(), 2u);  // the two calls of Mixed
  b.edit("A").get().triggers.erase(b.edit("A").get().triggers.begin() + 1);
  b.edit("B").get().on_entry.clear();
  auto compiled = compile(b.scenario(), registry);
  midas::exec::Executor ex(compiled);
  auto result = ex.run();
  EXPECT_EQ(result.agents[0].state, "Y");         // a stub condition never holds
  EXPECT_EQ(ex.variable("n"), Value(std::int64_t{0}));  // a stub result is the type's default
}

}  // namespace
