// The ISEN XML format: the seed's Table 3 read and written back, and every refusal, each at the
// right line with a message that says what is wrong.
#include <gtest/gtest.h>

#include "common/files.hpp"
#include "scenario/check.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/isen_xml.hpp"

namespace midas::scenario {
namespace {

const std::string kTable3 = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/table3.xml";

TEST(IsenXml, ReadsTheSeedsTable3) {
  Scenario s = read_isen_xml(read_file(kTable3), "table3.xml");
  ASSERT_EQ(s.variables.size(), 6u);
  EXPECT_EQ(s.variables[0].name, "c1");
  EXPECT_EQ(std::get<std::string>(s.variables[0].initial), "Display message");
  EXPECT_EQ(std::get<Vector>(s.variables[1].initial), (Vector{11, 22, 33, 44, 55, 66, 77, 88, 99}));
  EXPECT_EQ(std::get<bool>(s.variables[2].initial), true);
  EXPECT_EQ(std::get<bool>(s.variables[3].initial), false);
  EXPECT_EQ(std::get<std::int64_t>(s.variables[4].initial), 314159);
  EXPECT_TRUE(s.variables[4].constant);

  ASSERT_EQ(s.sequences.size(), 1u);
  const Sequence& seq = s.sequences[0];
  EXPECT_EQ(seq.name, "Collection1");
  ASSERT_EQ(seq.states.size(), 6u);
  EXPECT_FALSE(seq.all_states.has_value());
  ASSERT_NE(seq.initial(), nullptr);
  EXPECT_EQ(seq.initial()->name, "arm-position-for-transportation ptr3 rotr3 ptrt rotrt");

  const State& move = seq.states[1];
  EXPECT_EQ(move.name, "move-mobile-base pt1 pt2 ptrt rotrt abm");
  EXPECT_EQ(move.kind, StateKind::Normal);
  ASSERT_EQ(move.on_entry.size(), 3u);
  EXPECT_EQ(move.on_entry[2].handler, "on_entry23");
  ASSERT_EQ(move.on_do.size(), 1u);
  ASSERT_EQ(move.on_exit.size(), 1u);
  ASSERT_EQ(move.triggers.size(), 1u);
  EXPECT_EQ(move.triggers[0].event, "event3");
  EXPECT_EQ(move.triggers[0].note, "event3");
  EXPECT_EQ(move.triggers[0].next_state, "arm-position-in-front-of-scene table ptrt rotrt ptr1 rotr1");

  const State& last = seq.states.back();
  EXPECT_EQ(last.kind, StateKind::Final);
  EXPECT_EQ(last.note, "Open the gripper");
  EXPECT_EQ(print_handler_call(last.on_entry[1]), "CommandGripperOpen(GripperAction=SOPEN_GRIPPER_FULL)");
  ASSERT_EQ(last.triggers.size(), 1u);
  EXPECT_EQ(last.triggers[0].event, "Manus_ArmCommandFulfilled");
  EXPECT_TRUE(last.triggers[0].next_state.empty());
  ASSERT_EQ(last.triggers[0].actions.size(), 1u);
  EXPECT_EQ(last.triggers[0].actions[0].handler, "displayMessage");

  ASSERT_EQ(s.agents.size(), 1u);
  EXPECT_EQ(s.agents[0].name, "Automate1");
  EXPECT_EQ(s.agents[0].start_sequence, "Collection1");
  EXPECT_EQ(s.agents[0].start_priority, 1);
}

TEST(IsenXml, RecordsSourceLocations) {
  std::string text = read_file(kTable3);
  Scenario s = read_isen_xml(text, "table3.xml");
  const State& first = s.sequences[0].states[0];
  EXPECT_EQ(first.where.file, "table3.xml");
  // Where each part starts in the file, found by searching the text itself.
  auto line_of = [&](const std::string& needle) {
    std::size_t at = text.find(needle);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  };
  EXPECT_EQ(first.where.line, line_of("<state name=\"arm-position-for-transportation"));
  EXPECT_EQ(first.where.column, 7);
  EXPECT_EQ(first.on_entry[0].where.line, line_of("on_entry1()"));
  EXPECT_EQ(first.on_entry[0].where.column, 28);
  EXPECT_EQ(first.triggers[0].next_state_where.line, line_of("<transition note=\"event2\""));
}

TEST(IsenXml, Table3RoundTrips) {
  Scenario s = read_isen_xml(read_file(kTable3), "table3.xml");
  std::string written = write_isen_xml(s);
  Scenario again = read_isen_xml(written, "written.xml");
  EXPECT_EQ(again, s);
  EXPECT_EQ(write_isen_xml(again), written);  // the writer's form is a fixed point
}

TEST(IsenXml, WritesTheSeedsLayout) {
  Scenario s = read_isen_xml(read_file(kTable3), "table3.xml");
  std::string xml = write_isen_xml(s);
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Model_Xml xmlns=\"http://www.Root.com/schema\">\n"
                      "  <IsenPropertiesSet xmlns=\"\">\n",
                      0),
            0u)
      << xml;
  EXPECT_NE(xml.find("<constant name=\"c2\" type=\"vector\" contents=\"(11,22,33,44,55,66,77,88,99)\" />"),
            std::string::npos);
  EXPECT_NE(xml.find("<action>on_exit7(c3=$c3, c4=$c4)</action>"), std::string::npos);
  EXPECT_NE(xml.find("<transition note=\"event2\" next_state=\"move-mobile-base pt1 pt2 ptrt rotrt abm\" />"),
            std::string::npos);
  EXPECT_NE(xml.find("<agent name=\"Automate1\" start_sequence=\"Collection1\" start_priority=\"1\" />"),
            std::string::npos);
}

// A small scenario using every construct: variables, AllStates, conditions, results, notes.
const char* kFull = R"xml(<?xml version="1.0"?>
<Model_Xml xmlns="http://www.Root.com/schema">
  <IsenPropertiesSet xmlns="" name="every construct">
    <constant name="pose" type="VECTOR" contents="( 0.5, -1e-3 ,2 )"/>
    <variable name="found" type="boolean"/>
    <variable name="tries" type="integer" contents="3"/>
    <variable name="text" type="string" contents="  spaced &amp; &quot;quoted&quot; "/>
    <sequence name="main">
      <state name="AllStates" type="NORMAL_STATE">
        <on_do><action>WatchDog()</action></on_do>
        <on_event name="User_EmergencyStop">
          <action>CommandArmStop()</action>
          <transition note="emergency" next_state="failed"/>
        </on_event>
      </state>
      <state name="look" type="INITIAL_STATE" note="look around">
        <on_entry><action>$found = CommandCameraRecognize(Object=migralgine, Pose=$pose)</action></on_entry>
        <on_condition note="seen">
          <condition>IsTrue(Value=$found)</condition>
          <action>Log(Message="seen &lt;it&gt;")</action>
          <transition next_state="done"/>
        </on_condition>
        <on_event name="Tick" note="count down">
          <action>$tries = Decrement(Value=$tries)</action>
        </on_event>
        <on_condition>
          <condition>ElapsedInState(Seconds=30)</condition>
          <transition note="time-out" next_state="failed"/>
        </on_condition>
      </state>
      <state name="done" type="FINAL_STATE"/>
      <state name="failed" type="FINAL_STATE"/>
    </sequence>
    <agent name="robot" start_sequence="main" start_priority="2"/>
  </IsenPropertiesSet>
</Model_Xml>
)xml";

TEST(IsenXml, ReadsEveryConstruct) {
  Scenario s = read_isen_xml(kFull, "full.xml");
  EXPECT_EQ(s.name, "every construct");
  ASSERT_EQ(s.variables.size(), 4u);
  EXPECT_EQ(std::get<Vector>(s.variables[0].initial), (Vector{0.5, -1e-3, 2}));
  EXPECT_FALSE(s.variables[1].constant);
  EXPECT_EQ(std::get<bool>(s.variables[1].initial), false);  // no contents: the type's default
  EXPECT_EQ(std::get<std::string>(s.variables[3].initial), "  spaced & \"quoted\" ");
  const Sequence& seq = s.sequences[0];
  ASSERT_TRUE(seq.all_states.has_value());
  EXPECT_EQ(seq.all_states->on_do.size(), 1u);
  EXPECT_EQ(seq.states.size(), 3u);
  EXPECT_EQ(seq.find("AllStates"), &*seq.all_states);
  const State& look = seq.states[0];
  EXPECT_EQ(look.on_entry[0].result, "found");
  ASSERT_EQ(look.triggers.size(), 3u);
  EXPECT_EQ(look.triggers[0].kind, Trigger::Kind::Condition);
  EXPECT_EQ(look.triggers[0].condition.handler, "IsTrue");
  EXPECT_EQ(look.triggers[0].note, "seen");
  EXPECT_EQ(std::get<std::string>(look.triggers[0].actions[0].args[0].literal), "seen <it>");
  EXPECT_EQ(look.triggers[1].kind, Trigger::Kind::Event);
  EXPECT_EQ(look.triggers[1].note, "count down");
  EXPECT_TRUE(look.triggers[1].next_state.empty());
  EXPECT_EQ(look.triggers[2].note, "time-out");
  EXPECT_EQ(s.agents[0].start_priority, 2);

  Scenario again = read_isen_xml(write_isen_xml(s), "again.xml");
  EXPECT_EQ(again, s);
}

TEST(IsenXml, StringContentsWithLineBreaksAndTabsRoundTrip) {
  Scenario s = read_isen_xml(kFull, "full.xml");
  s.variables[3].initial = std::string("line one\nline two\tand a tab, \"quotes\" & <brackets>");
  s.sequences[0].states[0].note = "a note\nover two lines";
  Scenario again = read_isen_xml(write_isen_xml(s), "again.xml");
  EXPECT_EQ(again, s);
}

// ---- refusals ----

struct Expected {
  int line;
  int column;           // 0: any column
  std::string message;  // a part of the message
};

std::vector<Diagnostic> problems_of(const std::string& xml) {
  try {
    read_isen_xml(xml, "bad.xml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  return {};
}

void expect_refused(const std::string& xml, const std::vector<Expected>& expected) {
  auto problems = problems_of(xml);
  ASSERT_EQ(problems.size(), expected.size()) << InputError(problems).what();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(problems[i].where.file, "bad.xml");
    EXPECT_EQ(problems[i].where.line, expected[i].line) << problems[i].message;
    if (expected[i].column) {
      EXPECT_EQ(problems[i].where.column, expected[i].column) << problems[i].message;
    }
    EXPECT_NE(problems[i].message.find(expected[i].message), std::string::npos) << problems[i].message;
  }
}

// A valid scenario around `body` (the states of sequence "s"), with `decls` before the sequence.
std::string wrap(const std::string& body, const std::string& decls = "") {
  return "<Model_Xml><IsenPropertiesSet>\n" + decls + "<sequence name=\"s\">\n" + body +
         "</sequence>\n<agent name=\"a\" start_sequence=\"s\"/>\n</IsenPropertiesSet></Model_Xml>\n";
}

const char* kStart = "<state name=\"start\" type=\"INITIAL_STATE\"/>\n";  // line 3 of wrap()

TEST(IsenXmlRefusal, WrapIsValid) { EXPECT_TRUE(problems_of(wrap(kStart)).empty()); }

TEST(IsenXmlRefusal, XmlSyntax) {
  expect_refused("<Model_Xml>\n  <IsenPropertiesSet>\n  </Model_Xml>\n", {{3, 5, "closing tag </Model_Xml> does not match"}});
  expect_refused("<Model_Xml>\n<IsenPropertiesSet a=b/>", {{2, 0, "malformed attribute"}});
  expect_refused("", {{1, 1, "no root element"}});
  expect_refused("<Model_Xml>\n<IsenPropertiesSet>\n<sequence name=\"s\">", {{3, 0, "XML"}});
}

TEST(IsenXmlRefusal, WrongRoot) {
  expect_refused("<?xml version=\"1.0\"?>\n<IsenPropertiesSet/>\n", {{2, 1, "expected <Model_Xml>"}});
  expect_refused("<Model_Xml/>\n", {{1, 1, "has no <IsenPropertiesSet>"}});
  expect_refused(wrap(kStart) + "<Model_Xml/>\n", {{7, 1, "a second root element"}});
}

TEST(IsenXmlRefusal, TransitionToAStateThatDoesNotExist) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                      "  <on_event name=\"e\">\n"
                      "    <transition next_state=\"nowhere\"/>\n"
                      "  </on_event>\n"
                      "</state>\n"),
                 {{5, 29, "transition to 'nowhere', which is not a state in sequence 's'"}});
}

TEST(IsenXmlRefusal, TransitionToAllStates) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                      "  <on_event name=\"e\"><transition next_state=\"AllStates\"/></on_event>\n"
                      "</state>\n"
                      "<state name=\"AllStates\"/>\n"),
                 {{4, 0, "cannot be entered"}});
}

TEST(IsenXmlRefusal, TwoStatesOfOneName) {
  expect_refused(wrap(std::string(kStart) + "<state name=\"x\"/>\n<state name=\"x\" type=\"FINAL_STATE\"/>\n"),
                 {{5, 1, "two states named 'x' in sequence 's' (the first is at line 4)"}});
}

TEST(IsenXmlRefusal, NoInitialState) {
  expect_refused(wrap("<state name=\"x\"/>\n"), {{2, 1, "sequence 's' has no initial state"}});
}

TEST(IsenXmlRefusal, TwoInitialStates) {
  expect_refused(wrap(std::string(kStart) + "<state name=\"y\" type=\"INITIAL_STATE\"/>\n"),
                 {{4, 1, "second initial state"}});
}

TEST(IsenXmlRefusal, ConstantWhoseContentsDoNotFitItsType) {
  expect_refused(wrap(kStart,
                      "<constant name=\"pi\" type=\"integer\" contents=\"3.14\"/>\n"
                      "<constant name=\"b\" type=\"boolean\" contents=\"yes\"/>\n"
                      "<constant name=\"v\" type=\"vector\" contents=\"(1,two)\"/>\n"
                      "<constant name=\"w\" type=\"vector\" contents=\"1,2\"/>\n"
                      "<constant name=\"big\" type=\"integer\" contents=\"99999999999999999999\"/>\n"),
                 {{2, 46, "contents of constant 'pi' do not fit its type integer: '3.14' is not an INTEGER"},
                  {3, 0, "'yes' is not a BOOLEAN (true or false)"},
                  {4, 0, "'two' is not a number"},
                  {5, 0, "a VECTOR is written (n1,n2,...)"},
                  {6, 0, "is not an INTEGER"}});
}

TEST(IsenXmlRefusal, UnknownType) {
  expect_refused(wrap(kStart, "<constant name=\"x\" type=\"float\" contents=\"1.5\"/>\n"),
                 {{2, 26, "unknown type 'float' of constant 'x' (expected integer, boolean, string or vector)"}});
}

TEST(IsenXmlRefusal, UnknownStateType) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL STATE\"/>\n"),
                 {{2, 0, "sequence 's' has no initial state"},
                  {3, 27, "unknown state type 'INITIAL STATE' of state 'start'"}});
}

TEST(IsenXmlRefusal, MissingAttributes) {
  expect_refused(wrap(std::string(kStart) + "<state/>\n", "<constant type=\"integer\" contents=\"1\"/>\n"
                                                           "<constant name=\"k\" contents=\"1\"/>\n"
                                                           "<constant name=\"m\" type=\"integer\"/>\n"),
                 {{2, 1, "<constant> needs a name attribute"},
                  {3, 1, "needs a type attribute"},
                  {4, 1, "constant 'm' needs a contents attribute"},
                  {7, 1, "<state> needs a name attribute"}});
}

TEST(IsenXmlRefusal, UnknownElementsAndAttributes) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\" colour=\"red\">\n"
                      "  <on_enter><action>A()</action></on_enter>\n"
                      "  <on_event name=\"e\"><transition next_sate=\"start\"/></on_event>\n"
                      "  stray text\n"
                      "</state>\n"),
                 {{3, 42, "unknown attribute colour on <state>"},
                  {4, 3, "unknown element <on_enter> in <state>"},
                  {5, 22, "<transition> needs a next_state attribute"},
                  {5, 34, "unknown attribute next_sate on <transition>"},
                  {6, 3, "unexpected text 'stray text' in <state>"}});
}

// Text before an element's first child is held in the element itself (the reader parses with
// pugixml's parse_embed_pcdata): it is refused all the same, in every element.
TEST(IsenXmlRefusal, TextBeforeTheFirstChildOfAnyElement) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">first words\n"
                      "  <on_entry>in entry<action>A()</action></on_entry>\n"
                      "  <on_event name=\"e\">in event<transition next_state=\"start\">in transition</transition></on_event>\n"
                      "  <on_condition>in condition<condition>True()</condition></on_condition>\n"
                      "</state>\n"),
                 {{3, 42, "unexpected text 'first words' in <state>"},
                  {4, 13, "unexpected text 'in entry' in <on_entry>"},
                  {5, 22, "unexpected text 'in event' in <on_event>"},
                  {5, 61, "unexpected text 'in transition' in <transition>"},
                  {6, 17, "unexpected text 'in condition' in <on_condition>"}});
  expect_refused("<Model_Xml>root text<IsenPropertiesSet>set text\n"
                 "<constant name=\"c\" type=\"integer\" contents=\"1\">c text</constant>\n"
                 "<sequence name=\"s\">seq text\n"
                 "<state name=\"start\" type=\"INITIAL_STATE\"/>\n"
                 "</sequence>\n"
                 "<agent name=\"a\" start_sequence=\"s\">agent text</agent>\n"
                 "</IsenPropertiesSet></Model_Xml>\n",
                 {{1, 12, "unexpected text 'root text' in <Model_Xml>"},
                  {1, 40, "unexpected text 'set text' in <IsenPropertiesSet>"},
                  {2, 48, "unexpected text 'c text' in <constant>"},
                  {3, 20, "unexpected text 'seq text' in <sequence>"},
                  {6, 36, "unexpected text 'agent text' in <agent>"}});
}

// A handler call is one text: its own (PCDATA) or one CDATA section, not pieces, nor elements.
TEST(IsenXmlRefusal, HandlerCallTextInPieces) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                      "  <on_entry><action><![CDATA[A(x=\"<b>\")]]></action><action>B(<![CDATA[1]]>)</action>"
                      "<action>C()<x/></action></on_entry>\n"
                      "</state>\n"),
                 {{4, 52, "<action> is split in pieces"},
                  {4, 96, "<action> holds a handler call as text, not an element <x>"}});
}

TEST(IsenXml, HandlerCallInACdataSection) {
  Scenario s = read_isen_xml(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                                  "  <on_entry><action><![CDATA[A(x=\"<b>\")]]></action></on_entry>\n"
                                  "</state>\n"),
                             "cdata.xml");
  const HandlerCall& call = s.sequences.at(0).states.at(0).on_entry.at(0);
  EXPECT_EQ(std::get<std::string>(call.args.at(0).literal), "<b>");
  EXPECT_EQ(call.where.line, 4);
  EXPECT_EQ(call.where.column, 30);
}

TEST(IsenXmlRefusal, HandlerCallSyntaxAtItsPlace) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                      "  <on_entry><action>Open(a=&quot;x&quot;, b=)</action></on_entry>\n"
                      "  <on_exit><action>\n     Close(a=1 b=2)</action></on_exit>\n"
                      "  <on_event name=\"e\"><action/></on_event>\n"
                      "</state>\n"),
                 // &quot; counts 6 columns in the file, 1 character in the call
                 {{4, 45, "expected a value for the argument b"},
                  {6, 16, "expected ',' or ')' after the argument a"},
                  {7, 22, "empty <action>"}});
}

TEST(IsenXmlRefusal, UndeclaredVariablesAndStoringIntoConstants) {
  expect_refused(wrap("<state name=\"start\" type=\"INITIAL_STATE\">\n"
                      "  <on_entry><action>A(x=$nothing)</action><action>$c = B()</action>"
                      "<action>$v = C()</action><action>$w = D()</action></on_entry>\n"
                      "</state>\n",
                      "<constant name=\"c\" type=\"integer\" contents=\"1\"/>\n"
                      "<variable name=\"v\" type=\"integer\"/>\n"),
                 {{6, 21, "$nothing in A(x=...) is not a declared constant or variable"},
                  {6, 51, "which is a constant"},
                  {6, 101, "$w, which is not declared"}});
}

TEST(IsenXmlRefusal, DuplicateNames) {
  expect_refused("<Model_Xml><IsenPropertiesSet>\n"
                 "<constant name=\"c\" type=\"integer\" contents=\"1\"/>\n"
                 "<variable name=\"c\" type=\"integer\"/>\n"
                 "<sequence name=\"s\"><state name=\"i\" type=\"INITIAL_STATE\"/></sequence>\n"
                 "<sequence name=\"s\"><state name=\"i\" type=\"INITIAL_STATE\"/></sequence>\n"
                 "<agent name=\"a\" start_sequence=\"s\"/>\n"
                 "<agent name=\"a\" start_sequence=\"s\"/>\n"
                 "</IsenPropertiesSet></Model_Xml>\n",
                 {{3, 1, "two constants or variables named 'c' (the first is at line 2)"},
                  {5, 1, "two sequences named 's'"},
                  {7, 1, "two agents named 'a'"}});
}

TEST(IsenXmlRefusal, AgentsAndSequences) {
  expect_refused("<Model_Xml><IsenPropertiesSet>\n"
                 "<sequence name=\"s\"/>\n"
                 "<agent name=\"a\" start_sequence=\"t\" start_priority=\"high\"/>\n"
                 "</IsenPropertiesSet></Model_Xml>\n",
                 {{2, 1, "sequence 's' has no states"},
                  {3, 1, "agent 'a' starts sequence 't', which is not declared"},
                  {3, 52, "start_priority 'high' of agent 'a' is not an integer"}});
  expect_refused("<Model_Xml><IsenPropertiesSet>\n</IsenPropertiesSet></Model_Xml>\n",
                 {{1, 12, "the scenario has no <sequence>"}, {1, 12, "the scenario has no <agent>"}});
}

TEST(IsenXmlRefusal, TriggersAndAllStates) {
  expect_refused(wrap(std::string(kStart) +
                      "<state name=\"AllStates\" type=\"INITIAL_STATE\">\n"
                      "  <on_event><action>A()</action></on_event>\n"
                      "  <on_condition><action>A()</action></on_condition>\n"
                      "  <on_condition><condition>C()</condition><condition>D()</condition></on_condition>\n"
                      "  <on_event name=\"e\"><transition next_state=\"start\"/><transition next_state=\"start\"/></on_event>\n"
                      "</state>\n"
                      "<state name=\"AllStates\"/>\n"),
                 {{4, 1, "AllStates is always active, so it cannot be INITIAL_STATE"},
                  {5, 3, "<on_event> of state 'AllStates' needs a name attribute"},
                  {6, 3, "<on_condition> of state 'AllStates' needs a <condition>"},
                  {7, 43, "a second <condition>"},
                  {8, 54, "a second <transition>"},
                  {10, 1, "a second AllStates in sequence 's'"}});
}

TEST(IsenXmlRefusal, ReportsEveryProblemAtOnceInFileOrder) {
  auto problems = problems_of(wrap("<state name=\"x\" type=\"BAD\"/>\n<state name=\"x\"/>\n",
                                   "<constant name=\"k\" type=\"integer\" contents=\"z\"/>\n"));
  ASSERT_EQ(problems.size(), 4u) << InputError(problems).what();
  for (std::size_t i = 1; i < problems.size(); ++i) EXPECT_LE(problems[i - 1].where.line, problems[i].where.line);
}

TEST(IsenXmlRefusal, FormatsWithTheSourceLine) {
  std::string xml = wrap("<state name=\"x\"/>\n");
  try {
    read_isen_xml(xml, "bad.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.format(xml), "bad.xml:2:1: error: sequence 's' has no initial state (type=\"INITIAL_STATE\")\n"
                             "  <sequence name=\"s\">\n  ^");
  }
}

TEST(Check, ModelBuiltInCodeIsCheckedToo) {
  Scenario s;
  Sequence seq;
  seq.name = "s";
  State st;
  st.name = "only";
  seq.states.push_back(st);
  s.sequences.push_back(seq);
  s.agents.push_back(Agent{"a", "s", 1, {}});
  s.variables.push_back(Variable{"v", ValueType::Integer, std::string("text"), false, {}});
  auto problems = check_scenario(s);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].message.find("declared integer but holds a string"), std::string::npos);
  EXPECT_NE(problems[1].message.find("no initial state"), std::string::npos);
  EXPECT_THROW(require_valid(s), InputError);
}

}  // namespace
}  // namespace midas::scenario
