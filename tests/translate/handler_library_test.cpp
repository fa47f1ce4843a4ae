// Handler libraries: the SAM library matches its domain, and malformed libraries are refused
// with the line and what is wrong.
#include <gtest/gtest.h>

#include <regex>

#include "common/files.hpp"
#include "scenario/handler_call.hpp"
#include "translate/handler_library.hpp"

namespace midas::translate {
namespace {

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/";

// Operator name -> parameter names, read from the domain's text (no PDDL parser needed here).
std::map<std::string, std::vector<std::string>> domain_parameters(const std::string& pddl) {
  std::map<std::string, std::vector<std::string>> out;
  std::regex action(R"(\(:action\s+([a-z0-9-]+)\s+:parameters\s*\(([^)]*)\))");
  std::regex var(R"(\?[a-z0-9-]+)");
  for (auto it = std::sregex_iterator(pddl.begin(), pddl.end(), action); it != std::sregex_iterator(); ++it) {
    std::string params = (*it)[2];
    auto& list = out[(*it)[1]];
    for (auto v = std::sregex_iterator(params.begin(), params.end(), var); v != std::sregex_iterator(); ++v)
      list.push_back(v->str());
  }
  return out;
}

TEST(SamLibrary, DescribesEveryOperatorOfTheDomainWithItsParameters) {
  HandlerLibrary lib = read_handler_library(read_file(kSam + "handlers.yaml"), "handlers.yaml");
  auto domain = domain_parameters(read_file(kSam + "domain.pddl"));
  ASSERT_EQ(domain.size(), 16u);
  EXPECT_EQ(lib.operators.size(), domain.size());
  for (const auto& [name, params] : domain) {
    const OperatorHandlers* op = lib.find(name);
    ASSERT_NE(op, nullptr) << name;
    EXPECT_EQ(op->parameters, params) << name;
    ASSERT_FALSE(op->stages.empty()) << name;
    for (const Stage& st : op->stages) {
      EXPECT_FALSE(st.on_entry.empty()) << name << " does nothing";
      EXPECT_FALSE(st.completion_event.empty()) << name;
      EXPECT_FALSE(st.failure_events.empty()) << name;
      EXPECT_TRUE(st.timeout_seconds.has_value()) << name;
    }
  }
}

TEST(SamLibrary, HoldsTheSeedsCallsAndEmergencyBlock) {
  HandlerLibrary lib = read_handler_library(read_file(kSam + "handlers.yaml"), "handlers.yaml");
  EXPECT_EQ(lib.domain, "sam");
  EXPECT_EQ(lib.sequence, "Collection1");
  EXPECT_EQ(lib.agent, "Automate1");
  const OperatorHandlers* open = lib.find("open-clamp");
  ASSERT_NE(open, nullptr);
  EXPECT_EQ(scenario::print_handler_call(open->stages[0].on_entry[0]), "CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)");
  EXPECT_EQ(open->stages[0].completion_event, "Manus_ArmCommandFulfilled");
  ASSERT_EQ(lib.emergency.triggers.size(), 2u);
  EXPECT_EQ(lib.emergency.triggers[0].event, "User_EmergencyStop");
  EXPECT_EQ(lib.emergency.triggers[0].next_state, kFailedState);
  EXPECT_EQ(lib.emergency.triggers[0].actions[0].handler, "CommandArmStop");
  EXPECT_EQ(lib.emergency.triggers[0].actions[1].handler, "CommandBaseStop");
  EXPECT_EQ(lib.emergency.triggers[1].kind, scenario::Trigger::Kind::Condition);
  ASSERT_NE(lib.find("move-mobile-base"), nullptr);
  EXPECT_EQ(lib.find("move-mobile-base")->stages[0].on_entry[1].where.line > 0, true);
}

struct Expected {
  int line;
  int column;  // 0: any
  std::string message;
};

void expect_refused(const std::string& yaml, const std::vector<Expected>& expected) {
  std::vector<Diagnostic> problems;
  try {
    read_handler_library(yaml, "lib.yaml");
  } catch (const InputError& e) {
    problems = e.diagnostics();
  }
  ASSERT_EQ(problems.size(), expected.size()) << (problems.empty() ? "accepted" : InputError(problems).what());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(problems[i].where.file, "lib.yaml");
    EXPECT_EQ(problems[i].where.line, expected[i].line) << problems[i].message;
    if (expected[i].column) {
      EXPECT_EQ(problems[i].where.column, expected[i].column) << problems[i].message;
    }
    EXPECT_NE(problems[i].message.find(expected[i].message), std::string::npos) << problems[i].message;
  }
}

TEST(HandlerLibraryRefusal, YamlSyntax) {
  expect_refused("operators:\n  a: [1, 2\n", {{3, 0, "YAML:"}});
  expect_refused("- a\n- b\n", {{1, 1, "a YAML mapping with an 'operators' key"}});
  expect_refused(std::string(200, '[') + "\n", {{1, 65, "nested more than 64 deep"}});
}

TEST(HandlerLibraryRefusal, UnknownKeysAndMissingOperators) {
  expect_refused("domain: x\noperatorz: {}\n",
                 {{1, 1, "the library has no 'operators' mapping"}, {2, 1, "unknown key 'operatorz' in the library"}});
  expect_refused("operators:\n  open:\n    on_entry:\n      - Open()\n    completion_evnt: Done\n",
                 {{2, 3, "needs a completion_event or a completion_condition"},
                  {5, 5, "unknown key 'completion_evnt' in operator 'open'"}});
}

TEST(HandlerLibraryRefusal, CallSyntaxAtItsColumn) {
  expect_refused("operators:\n  open:\n    on_entry:\n      - Open(a=1 b=2)\n      - 'Close(x=)'\n"
                 "    completion_event: Done\n",
                 {{4, 18, "expected ',' or ')' after the argument a"}, {5, 18, "expected a value for the argument x"}});
}

TEST(HandlerLibraryRefusal, ParametersMustBeDeclared) {
  expect_refused("operators:\n  move:\n    parameters: ?from ?to\n    on_entry:\n"
                 "      - Go(Target=?to, Via=?via)\n    completion_event: Arrived\n"
                 "  stop:\n    on_entry:\n      - Stop(At=?here)\n    completion_event: Stopped\n",
                 {{5, 9, "?via in Go(Via=...) is not a parameter of the operator"},
                  {9, 9, "?here in Stop(At=...) is not a parameter of the operator (it has none)"}});
  expect_refused("operators:\n  move:\n    parameters: ?a from ?a\n    completion_event: E\n",
                 {{3, 17, "parameter 'from' of operator 'move' should be written ?name"},
                  {3, 17, "parameter ?a of operator 'move' is declared twice"}});
}

TEST(HandlerLibraryRefusal, TimeoutsAndEvents) {
  expect_refused("operators:\n  a:\n    completion_event: E\n    timeout: 0\n"
                 "  b:\n    completion_event: E\n    timeout: 2.5\n"
                 "  c:\n    completion_event: two words\n    failure_events: [ok, 'not ok']\n",
                 {{4, 14, "timeout '0' of operator 'a' is not a positive whole number of seconds"},
                  {7, 14, "timeout '2.5'"},
                  {9, 23, "event name 'two words' is not a name"},
                  {10, 26, "event name 'not ok' is not a name"}});
}

TEST(HandlerLibraryRefusal, ConstantsAndBlocks) {
  expect_refused("constants:\n  - {name: pi, type: integer, contents: 3.14}\n  - {name: f, type: float, contents: 1}\n"
                 "  - {name: v, type: vector, contents: [1, x]}\n  - {name: pi, type: string, contents: s}\n"
                 "emergency:\n  triggers:\n    - event: Stop\n      next_state: Somewhere\n    - actions: [A()]\n"
                 "operators: {}\n",
                 {{2, 41, "the contents of constant 'pi' do not fit its type integer"},
                  {3, 21, "unknown type 'float' of constant 'f'"},
                  {4, 43, "an element of vector constant 'v' is not a number"},
                  {5, 5, "two constants or variables named 'pi'"},
                  {9, 19, "next_state 'Somewhere' of a trigger in emergency is neither PlanFailed nor PlanCompleted"},
                  {10, 7, "a trigger needs an event or a condition"}});
}

TEST(HandlerLibraryRefusal, OperatorDescribedTwice) {
  expect_refused("operators:\n  a:\n    completion_event: E\n  A:\n    completion_event: E\n",
                 {{4, 3, "operator 'a' is described twice (the first at line 2)"}});
}

TEST(HandlerLibrary, AcceptsListsOrSingleValuesAndVectorsBothWays) {
  HandlerLibrary lib = read_handler_library(
      "constants:\n  - {name: home, type: vector, contents: [0, 0.5, -1]}\n"
      "  - {name: away, type: vector, contents: '(1,2)'}\nvariables:\n  - {name: seen, type: boolean}\n"
      "operators:\n  look:\n    parameters:\n      - ?x\n      - ?y\n    on_entry: Look(At=?x, From=$home)\n"
      "    completion_condition: $seen = Seen(Object=?y)\n    failure_conditions:\n      - Lost()\n",
      "lib.yaml");
  ASSERT_EQ(lib.variables.size(), 3u);
  EXPECT_EQ(std::get<scenario::Vector>(lib.variables[0].initial), (scenario::Vector{0, 0.5, -1}));
  EXPECT_EQ(std::get<scenario::Vector>(lib.variables[1].initial), (scenario::Vector{1, 2}));
  EXPECT_FALSE(lib.variables[2].constant);
  const OperatorHandlers* look = lib.find("look");
  ASSERT_NE(look, nullptr);
  EXPECT_EQ(look->parameters, (std::vector<std::string>{"?x", "?y"}));
  ASSERT_EQ(look->stages[0].on_entry.size(), 1u);
  ASSERT_TRUE(look->stages[0].completion_condition.has_value());
  EXPECT_EQ(look->stages[0].completion_condition->result, "seen");
  EXPECT_EQ(look->stages[0].failure_conditions.size(), 1u);
}

TEST(HandlerLibrary, ReadsAnOperatorOfSeveralStages) {
  HandlerLibrary lib = read_handler_library(
      "operators:\n  fetch:\n    parameters: ?o ?p\n    note: fetch the ?o\n    stages:\n"
      "      - name: closer\n        note: drive closer to the ?o\n        on_entry: Approach(Object=?o)\n"
      "        completion_event: Near\n        failure_events: Far\n        on_failure: Stop()\n        timeout: 90\n"
      "      - on_entry: Reach(Pose=?p)\n        completion_event: Reached\n",
      "lib.yaml");
  const OperatorHandlers* fetch = lib.find("fetch");
  ASSERT_NE(fetch, nullptr);
  EXPECT_EQ(fetch->note, "fetch the ?o");
  ASSERT_EQ(fetch->stages.size(), 2u);
  EXPECT_EQ(fetch->stages[0].name, "closer");
  EXPECT_EQ(fetch->stages[0].note, "drive closer to the ?o");
  EXPECT_EQ(fetch->stages[0].on_entry[0].handler, "Approach");
  EXPECT_EQ(fetch->stages[0].completion_event, "Near");
  EXPECT_EQ(fetch->stages[0].failure_events, std::vector<std::string>{"Far"});
  EXPECT_EQ(fetch->stages[0].on_failure[0].handler, "Stop");
  EXPECT_EQ(fetch->stages[0].timeout_seconds, 90);
  EXPECT_EQ(fetch->stages[0].where.line, 6);
  EXPECT_EQ(fetch->stages[1].name, "");
  EXPECT_EQ(fetch->stages[1].note, "");  // the operator's, when translated
  EXPECT_EQ(fetch->stages[1].completion_event, "Reached");
  EXPECT_FALSE(fetch->stages[1].timeout_seconds.has_value());
  // The single-stage form reads into one stage.
  HandlerLibrary one = read_handler_library("operators:\n  a:\n    note: n\n    completion_event: E\n", "lib.yaml");
  ASSERT_EQ(one.find("a")->stages.size(), 1u);
  EXPECT_EQ(one.find("a")->stages[0].completion_event, "E");
  EXPECT_EQ(one.find("a")->stages[0].note, "");
  EXPECT_EQ(one.find("a")->note, "n");
}

TEST(HandlerLibraryRefusal, Stages) {
  // Stage keys beside `stages`, a stage without a completion, a parameter not declared.
  expect_refused("operators:\n  a:\n    parameters: ?x\n    completion_event: E\n    stages:\n"
                 "      - on_entry: Go(To=?y)\n      - completion_event: F\n        timeout: 0\n",
                 {{4, 5, "'completion_event' of operator 'a' belongs in one of its stages"},
                  {6, 9, "stage 1 of operator 'a' needs a completion_event or a completion_condition"},
                  {6, 19, "?y in Go(To=...) is not a parameter of the operator"},
                  {8, 18, "timeout '0' of stage 2 of operator 'a' is not a positive whole number of seconds"}});
  expect_refused("operators:\n  a:\n    stages: []\n  b:\n    stages:\n      - Go()\n",
                 {{3, 13, "'stages' of operator 'a' is a list of stages"},
                  {6, 9, "stage 1 of operator 'b' is a mapping"}});
  expect_refused("operators:\n  a:\n    stages:\n      - {name: up, completion_event: E}\n"
                 "      - {name: up, completion_event: F}\n      - {name: 'two words', completion_event: G, tmeout: 3}\n",
                 {{5, 16, "two stages of operator 'a' are named 'up'"},
                  {6, 16, "name 'two words' of stage 3 of operator 'a' is not a word"},
                  {6, 50, "unknown key 'tmeout' in stage 3 of operator 'a'"}});
  expect_refused("operators:\n  a:\n    name: up\n    completion_event: E\n",
                 {{3, 11, "'name' names a stage of operator 'a'; the operator has no 'stages'"}});
}

}  // namespace
}  // namespace midas::translate
