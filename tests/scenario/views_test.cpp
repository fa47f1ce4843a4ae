// The DOT and SCXML views: every state and transition shows, AllStates apart, and the SCXML is a
// consistent state chart (unique ids, targets and initials that exist).
#include <gtest/gtest.h>

#include <pugixml.hpp>

#include <set>

#include "common/files.hpp"
#include "scenario/dot.hpp"
#include "scenario/formats.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/scxml.hpp"

namespace midas::scenario {
namespace {

Scenario table3() {
  return read_isen_xml(read_file(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/table3.xml"), "table3.xml");
}

// Table 3 plus an AllStates block, a condition, a result and a string needing escapes.
Scenario with_all_states() {
  Scenario s = table3();
  s.variables.push_back(Variable{"seen", ValueType::Boolean, false, false, {}});
  State all;
  all.name = kAllStates;
  all.on_do.push_back(parse_handler_call("WatchDog()"));
  Trigger stop;
  stop.event = "User_EmergencyStop";
  stop.actions.push_back(parse_handler_call("CommandArmStop()"));
  stop.next_state = "open-gripper-holding-object soda-can pt15 abm ptrd rotrd";
  all.triggers.push_back(stop);
  Trigger cond;
  cond.kind = Trigger::Kind::Condition;
  cond.condition = parse_handler_call("$seen = IsSeen(What=\"a <b> & 'c'\")");
  cond.next_state = "move-mobile-base pt1 pt2 ptrt rotrt abm";
  all.triggers.push_back(cond);
  s.sequences[0].all_states = all;
  return s;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Dot, ShowsEveryStateTransitionAndHandler) {
  Scenario s = with_all_states();
  std::string dot = write_dot(s);
  EXPECT_EQ(dot.rfind("digraph \"scenario\" {", 0), 0u);
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
  EXPECT_EQ(count(dot, "{"), count(dot, "}"));
  for (const auto& st : s.sequences[0].states) EXPECT_NE(dot.find("<b>" + st.name + "</b>"), std::string::npos) << st.name;
  // One arrow per transition (5 in the sequence, 2 from AllStates) and one from the start dot.
  EXPECT_EQ(count(dot, " -> "), 8u);
  EXPECT_NE(dot.find("q0_start -> q0_s0;"), std::string::npos);
  EXPECT_NE(dot.find("q0_s0 -> q0_s1 [label=\"event2\"]"), std::string::npos);
  EXPECT_NE(dot.find("ON_ENTRY: on_entry21()"), std::string::npos);
  EXPECT_NE(dot.find("ON_DO: on_do7(c3=$c3)"), std::string::npos);
  EXPECT_NE(dot.find("ON_EXIT: on_exit7(c3=$c3, c4=$c4)"), std::string::npos);
  // The final state's event stays in the state: listed in its box, escaped for HTML.
  EXPECT_NE(dot.find("on Manus_ArmCommandFulfilled /<br/>displayMessage(Message=&quot;Object drop."), std::string::npos);
  EXPECT_NE(dot.find("peripheries=2"), std::string::npos);
  EXPECT_NE(dot.find("label=\"AllStates: always active\"; style=dashed;"), std::string::npos);
  EXPECT_NE(dot.find("q0_all -> q0_s5 [label=\"User_EmergencyStop /\\nCommandArmStop()\", style=dashed]"),
            std::string::npos);
  EXPECT_NE(dot.find("[$seen = IsSeen(What=\\\"a <b> & 'c'\\\")]"), std::string::npos);
  EXPECT_NE(dot.find("ON_DO: WatchDog()"), std::string::npos);
}

TEST(Scxml, CallsBecomeEcmascript) {
  EXPECT_EQ(ecmascript_call(parse_handler_call("CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)")),
            "CommandGripperOpen({GripperAction: 'SOPEN_GRIPPER_FULL'})");
  EXPECT_EQ(ecmascript_call(parse_handler_call(R"($r = F(i=-3, b=true, s="it's \\ \"x\"\n", v=(1,2.5), x=$c3))")),
            R"(r = F({i: -3, b: true, s: 'it\'s \\ "x"\n', v: [1, 2.5], x: c3}))");
  EXPECT_EQ(ecmascript_call(parse_handler_call("on_entry1()")), "on_entry1({})");
}

class ScxmlChart : public ::testing::Test {
 protected:
  void SetUp() override {
    text_ = write_scxml(with_all_states());
    ASSERT_TRUE(doc_.load_string(text_.c_str())) << text_;
    root_ = doc_.document_element();
    for (pugi::xpath_node n : doc_.select_nodes("//*[@id]")) {
      std::string id = n.node().attribute("id").value();
      EXPECT_TRUE(ids_.insert(id).second) << "id given twice: " << id;
    }
  }
  std::string text_;
  pugi::xml_document doc_;
  pugi::xml_node root_;
  std::set<std::string> ids_;
};

TEST_F(ScxmlChart, IsAnScxmlDocumentWithTheDatamodel) {
  EXPECT_STREQ(root_.name(), "scxml");
  EXPECT_STREQ(root_.attribute("xmlns").value(), kScxmlNamespace);
  EXPECT_STREQ(root_.attribute("version").value(), "1.0");
  EXPECT_STREQ(root_.attribute("datamodel").value(), "ecmascript");
  auto data = doc_.select_nodes("/scxml/datamodel/data");
  ASSERT_EQ(data.size(), 8u);  // the scenario's 7 and the bookkeeping
  EXPECT_STREQ(data[7].node().attribute("id").value(), "isen");
  EXPECT_STREQ(data[0].node().attribute("expr").value(), "'Display message'");
  EXPECT_STREQ(data[1].node().attribute("expr").value(), "[11, 22, 33, 44, 55, 66, 77, 88, 99]");
  EXPECT_STREQ(data[4].node().attribute("expr").value(), "314159");
}

TEST_F(ScxmlChart, EveryTargetAndInitialExists) {
  std::size_t transitions = 0;
  for (pugi::xpath_node n : doc_.select_nodes("//transition[@target]")) {
    ++transitions;
    EXPECT_TRUE(ids_.count(n.node().attribute("target").value())) << n.node().attribute("target").value();
  }
  // 5 in the sequence, 2 from AllStates, the agent's end and the chart's.
  EXPECT_EQ(transitions, 9u);
  for (pugi::xpath_node n : doc_.select_nodes("//*[@initial]")) {
    std::string initial = n.node().attribute("initial").value();
    EXPECT_TRUE(n.node().find_child_by_attribute("id", initial.c_str())) << initial;
  }
  for (pugi::xpath_node n : doc_.select_nodes("//*[@id]")) {
    std::string id = n.node().attribute("id").value();
    EXPECT_EQ(id.find(' '), std::string::npos) << id;
  }
}

TEST(Scxml, NameIsAnNmtokenAndTheOriginalIsKept) {
  Scenario s = table3();
  s.name = "sam scenario";
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(write_scxml(s).c_str()));
  EXPECT_STREQ(doc.document_element().attribute("name").value(), "sam_scenario");
  EXPECT_STREQ(doc.document_element().attribute("isen:name").value(), "sam scenario");
  s.name = "sam.scenario-2";
  ASSERT_TRUE(doc.load_string(write_scxml(s).c_str()));
  EXPECT_STREQ(doc.document_element().attribute("name").value(), "sam.scenario-2");
  EXPECT_FALSE(doc.document_element().attribute("isen:name"));
}

TEST_F(ScxmlChart, AgentHoldsItsRunAndItsEnd) {
  pugi::xml_node agent = root_.child("state").child("parallel").child("state");
  ASSERT_TRUE(agent);
  EXPECT_STREQ(agent.attribute("id").value(), "Automate1");
  EXPECT_STREQ(agent.attribute("initial").value(), "Automate1.run");
  pugi::xml_node run = agent.child("state");
  EXPECT_STREQ(run.attribute("id").value(), "Automate1.run");
  EXPECT_STREQ(run.attribute("isen:sequence").value(), "Collection1");
  EXPECT_STREQ(run.attribute("initial").value(), "arm-position-for-transportation_ptr3_rotr3_ptrt_rotrt");
  pugi::xml_node end = agent.find_child_by_attribute("transition", "event", "done.state.Automate1.run");
  ASSERT_TRUE(end);
  EXPECT_STREQ(end.attribute("target").value(), "Automate1.ended");
  EXPECT_STREQ(end.attribute("type").value(), "internal");
  EXPECT_TRUE(agent.find_child_by_attribute("final", "id", "Automate1.ended"));
  EXPECT_TRUE(root_.find_child_by_attribute("final", "id", "end"));
}

TEST_F(ScxmlChart, EventsWaitForTheTickAndEngineEventsAreNotTakenForThem) {
  pugi::xml_node top = root_.child("state");
  std::vector<pugi::xml_node> t(top.children("transition").begin(), top.children("transition").end());
  ASSERT_EQ(t.size(), 3u);
  EXPECT_STREQ(t[0].attribute("event").value(), "*");
  EXPECT_STREQ(t[0].attribute("cond").value(), "_event.type === 'external' && _event.name !== 'isen.tick'");
  EXPECT_STREQ(t[1].attribute("event").value(), "isen.tick");
  EXPECT_STREQ(t[2].attribute("cond").value(), "_event.type !== 'external'");
  // No transition of the chart waits for an ISEN event by name: `done` cannot match done.state.*.
  for (pugi::xpath_node n : doc_.select_nodes("//transition[@event]")) {
    std::string e = n.node().attribute("event").value();
    EXPECT_TRUE(e == "*" || e == "isen.tick" || e.rfind("done.state.", 0) == 0) << e;
  }
}

TEST_F(ScxmlChart, AllStatesStepsFirstAndItsTransitionsKeepTheAgent) {
  pugi::xml_node run = doc_.select_node("//state[@id='Automate1.run']").node();
  pugi::xml_node step = run.find_child_by_attribute("transition", "isen:step", "AllStates");
  ASSERT_TRUE(step);
  EXPECT_STREQ(step.attribute("cond").value(), "isen.due('Automate1', 'all')");
  EXPECT_STREQ(step.child_value("script"), "isen.phase = 'state'; WatchDog({}); ");
  pugi::xml_node chain = step.child("if");
  EXPECT_STREQ(chain.attribute("cond").value(), "isen.take('User_EmergencyStop')");
  EXPECT_STREQ(chain.child("elseif").attribute("cond").value(), "seen = IsSeen({What: 'a <b> & \\'c\\''})");
  EXPECT_STREQ(chain.child_value("script"), "CommandArmStop({}); isen.fire(1);");
  pugi::xml_node stop = run.find_child_by_attribute("transition", "cond", "isen.fired === 1");
  ASSERT_TRUE(stop);
  EXPECT_STREQ(stop.attribute("type").value(), "internal");
  EXPECT_STREQ(stop.attribute("target").value(), "open-gripper-holding-object_soda-can_pt15_abm_ptrd_rotrd");
  EXPECT_STREQ(stop.child_value("script"), "isen.fired = 0;");  // into a final state: the end ends the turn
}

TEST_F(ScxmlChart, HandlersAndTriggersMapToScxml) {
  pugi::xml_node move = doc_.select_node("//state[@isen:name='move-mobile-base pt1 pt2 ptrt rotrt abm']").node();
  ASSERT_TRUE(move);
  EXPECT_STREQ(move.child("onentry").child_value("script"), "on_entry21({}); on_entry22({}); on_entry23({}); ");
  EXPECT_STREQ(move.child("onexit").child_value("script"), "on_exit2({}); ");
  pugi::xml_node step = move.find_child_by_attribute("transition", "isen:step", "state");
  ASSERT_TRUE(step);
  EXPECT_FALSE(step.attribute("target"));
  EXPECT_STREQ(step.attribute("cond").value(), "isen.due('Automate1', 'state')");
  EXPECT_STREQ(step.child_value("script"), "on_do2({}); ");
  pugi::xml_node chain = step.child("if");
  EXPECT_STREQ(chain.attribute("cond").value(), "isen.take('event3')");
  EXPECT_TRUE(chain.child("else"));
  // Triggers are numbered through the chart: AllStates' two, the first state's, then this one.
  EXPECT_NE(std::string(chain.child_value("script")).find("isen.fire(4);"), std::string::npos);
  pugi::xml_node go = move.find_child_by_attribute("transition", "cond", "isen.fired === 4");
  ASSERT_TRUE(go);
  EXPECT_STREQ(go.attribute("target").value(), "arm-position-in-front-of-scene_table_ptrt_rotrt_ptr1_rotr1");
  EXPECT_FALSE(go.attribute("type"));
  EXPECT_STREQ(go.child_value("script"), "isen.next();");
  // A FINAL_STATE is a <final> even with a trigger: entering it ends the agent.
  pugi::xml_node last = doc_.select_node("//*[@isen:name='open-gripper-holding-object soda-can pt15 abm ptrd rotrd']").node();
  EXPECT_STREQ(last.name(), "final");
  EXPECT_FALSE(last.child("transition"));
}

TEST(Scxml, TheTickEventIsReserved) {
  Scenario s = table3();
  s.sequences[0].states[0].triggers[0].event = "isen.tick";
  s.sequences[0].states[0].triggers[0].where = {"t.xml", 3, 7};
  try {
    write_scxml(s);
    FAIL() << "an event named isen.tick was written";
  } catch (const InputError& e) {
    EXPECT_NE(e.format().find("t.xml:3:7: error: state 'arm-position-for-transportation ptr3 rotr3 ptrt rotrt' waits for "
                              "the event 'isen.tick', which the SCXML view reserves"),
              std::string::npos)
        << e.format();
  }
}

TEST(Scxml, TheBookkeepingTakesAFreeName) {
  Scenario s = table3();
  s.variables.push_back(Variable{"isen", ValueType::Integer, std::int64_t{1}, false, {}});
  std::string text = write_scxml(s);
  EXPECT_NE(text.find("<data id=\"isen_2\" expr=\"({queue"), std::string::npos);
  EXPECT_NE(text.find("isen_2.due('Automate1', 'state')"), std::string::npos);
}

TEST(Scxml, AgentsStepInPriorityOrder) {
  Scenario s = table3();
  s.agents.push_back(Agent{"Early", s.agents[0].start_sequence, 0, {}});
  std::string text = write_scxml(s);
  EXPECT_NE(text.find("running: ['Early', 'Automate1']"), std::string::npos);
  EXPECT_LT(text.find("isen:agent=\"Early\""), text.find("isen:agent=\"Automate1\""));
}

TEST(Scxml, StateIdsNeverTakeADataId) {
  Scenario s = table3();
  s.sequences[0].states[1].name = "c1";
  s.sequences[0].states[0].triggers[0].next_state = "c1";
  std::string text = write_scxml(s);
  EXPECT_NE(text.find("<data id=\"c1\""), std::string::npos);
  EXPECT_NE(text.find("<state id=\"c1_2\" isen:name=\"c1\""), std::string::npos);
  EXPECT_NE(text.find("target=\"c1_2\""), std::string::npos);
}

TEST(Scxml, FinalStatesWithoutTriggersAreFinal) {
  Scenario s = table3();
  s.sequences[0].states.back().triggers.clear();
  std::string text = write_scxml(s);
  EXPECT_NE(text.find("<final id=\"open-gripper-holding-object_soda-can_pt15_abm_ptrd_rotrd\""), std::string::npos);
}

TEST(ScenarioFormats, TheRegistryListsEachWriterOnceAndItsHelp) {
  EXPECT_EQ(scenario_formats().names(), (std::vector<std::string>{"isen", "dot", "scxml"}));
  Scenario s = with_all_states();
  EXPECT_EQ(scenario_formats().at("isen").write(s), write_isen_xml(s));
  EXPECT_EQ(scenario_formats().at("dot").write(s), write_dot(s));
  EXPECT_EQ(scenario_formats().at("scxml").write(s), write_scxml(s));
  EXPECT_EQ(scenario_formats().find("png"), nullptr);
  try {
    scenario_formats().at("png");
    ADD_FAILURE() << "an unknown format was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown scenario format 'png'; known: isen, dot, scxml");
  }
  std::string help = scenario_formats().help("dot");
  EXPECT_NE(help.find("dot (default): Graphviz"), std::string::npos) << help;
  EXPECT_NE(help.find("isen: the seed's ISEN XML"), std::string::npos) << help;
}

}  // namespace
}  // namespace midas::scenario
