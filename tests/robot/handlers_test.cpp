// The handlers of examples/sam/robot.yaml bound to the simulated robot: every call of
// examples/sam/handlers.yaml resolves, word arguments are checked against the world, and a call
// becomes a command.
#include <gtest/gtest.h>

#include <set>

#include "scenario/handler_call.hpp"
#include "scenario_run.hpp"

namespace midas::robot {
namespace {

using testing::ScenarioRun;

TEST(SamHandlers, RegistersTheDocumentedHandlers) {
  world::World w = testing::corridor();
  world::RoutePlanner planner(w);
  SimRobot robot(::midas::testing::sam_robot(), w, planner);
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  std::size_t builtins = handlers.size();
  testing::register_sam(handlers, robot);
  EXPECT_EQ(handlers.size(), builtins + ::midas::testing::sam_robot().handler_names().size());
  for (const std::string& name : ::midas::testing::sam_robot().handler_names()) EXPECT_NE(handlers.find(name), nullptr) << name;
  const exec::HandlerSpec* move = handlers.find("CommandBaseMoveTo");
  ASSERT_EQ(move->params.size(), 2u);
  EXPECT_EQ(move->params[0].name, "Target");
  EXPECT_EQ(move->params[0].words, (std::vector<std::string>{"pt1", "pt2", "pt3", "pt4", "pt5"}));
  EXPECT_EQ(exec::signature_text(*handlers.find("Base_IsBumperPressed")), "Base_IsBumperPressed() -> BOOLEAN");
}

// Every handler the library calls, in every state the translator writes, is in the registry.
TEST(SamHandlers, EveryCallOfTheTable2ScenarioResolves) {
  ScenarioRun run(testing::table2_plan());
  EXPECT_TRUE(exec::check(run.scenario, run.handlers).empty());
  std::set<std::string> called;
  for (const auto& seq : run.scenario.sequences) {
    auto note = [&](const scenario::State& s) {
      for (const auto* list : {&s.on_entry, &s.on_do, &s.on_exit})
        for (const auto& c : *list) called.insert(c.handler);
      for (const auto& t : s.triggers) {
        if (t.kind == scenario::Trigger::Kind::Condition) called.insert(t.condition.handler);
        for (const auto& c : t.actions) called.insert(c.handler);
      }
    };
    for (const auto& s : seq.states) note(s);
    if (seq.all_states) note(*seq.all_states);
  }
  for (const std::string& name : ::midas::testing::sam_robot().handler_names())
    if (name != "CommandArmOpenDoor") {  // Table 2 opens no door (replan_test.cpp's plans do)
      EXPECT_TRUE(called.count(name)) << name << " is registered but the scenario never calls it";
    }
  for (const std::string& name : called) EXPECT_NE(run.handlers.find(name), nullptr) << name;
}

TEST(SamHandlers, RefuseAtLoadAPlaceTheWorldDoesNotHave) {
  plan::Plan plan = plan::read_plan("0: (move-mobile-base pt1 pt9 ptrt rotrt abm) [1]\n", "bad.plan");
  world::World w = testing::corridor();
  world::RoutePlanner planner(w);
  SimRobot robot(::midas::testing::sam_robot(), w, planner);
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  testing::register_sam(handlers, robot);
  std::string lib_file = testing::example("handlers.yaml");
  auto library = translate::read_handler_library(read_file(lib_file), lib_file);
  auto problems = exec::check(translate::translate(plan, library, "bad.plan"), handlers);
  ASSERT_FALSE(problems.empty());
  EXPECT_NE(problems[0].message.find("pt9"), std::string::npos) << problems[0].message;
}

TEST(SamHandlers, ACallBecomesACommand) {
  world::World w = testing::corridor();
  world::RoutePlanner planner(w);
  SimRobot robot(::midas::testing::sam_robot(), w, planner);
  exec::HandlerRegistry handlers = exec::HandlerRegistry::with_builtins();
  testing::register_sam(handlers, robot);
  scenario::Scenario sc;
  sc.name = "one call";
  scenario::Sequence seq;
  seq.name = "S";
  scenario::State start;
  start.name = "Start";
  start.kind = scenario::StateKind::Initial;
  start.on_entry.push_back(scenario::parse_handler_call("CommandGripperClose(GripperAction=SCLOSE_GRIPPER_ON_OBJECT)"));
  scenario::Trigger t;
  t.kind = scenario::Trigger::Kind::Event;
  t.event = "Manus_ArmCommandFailed";
  t.next_state = "End";
  start.triggers.push_back(t);
  scenario::State end;
  end.name = "End";
  end.kind = scenario::StateKind::Final;
  seq.states = {start, end};
  sc.sequences.push_back(seq);
  sc.agents.push_back({"A", "S", 1, {}});
  auto compiled = exec::compile(sc, handlers);
  exec::Executor ex(compiled);
  robot.connect(ex);
  while (ex.step()) robot.advance(ex.now());
  ASSERT_EQ(robot.commands().size(), 1u);
  EXPECT_EQ(command_text(robot.commands()[0].command), "gripper.close(action=SCLOSE_GRIPPER_ON_OBJECT) #1");
  EXPECT_TRUE(ex.result().all_final());
}

}  // namespace
}  // namespace midas::robot
