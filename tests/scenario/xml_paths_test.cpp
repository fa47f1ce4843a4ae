// The ISEN reader's two ways: XmlTokens reads the text itself, pugixml's DOM reads what it leaves.
// Whatever the direct reading takes, it reads as the DOM does (same scenario at the same places,
// or the same diagnostics); what it leaves to pugixml (syntax errors above all) keeps pugixml's
// messages. The fuzzer (fuzz/scenario_xml.cpp) checks the same on random inputs.
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "common/files.hpp"
#include "scenario/isen_xml.hpp"
#include "scenario/xml_events.hpp"
#include "scenario/xml_tokens.hpp"
#include "../support/scenario_locations.hpp"

namespace midas::scenario {
namespace {

using midas::testing::locations;

// "read" or every diagnostic, each as line:col: message.
std::string outcome(Scenario (*read)(std::string_view, const std::string&), const std::string& xml,
                    std::optional<Scenario>* scenario = nullptr) {
  try {
    Scenario s = read(xml, "x.xml");
    if (scenario) *scenario = s;
    return "read";
  } catch (const InputError& e) {
    std::string out;
    for (const auto& d : e.diagnostics())
      out += std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + ": " + d.message + "\n";
    return out;
  }
}

void expect_same_both_ways(const std::string& xml) {
  SCOPED_TRACE(xml);
  std::optional<Scenario> direct, dom;
  std::string a, b;
  ASSERT_NO_THROW(a = outcome(read_isen_xml_tokens, xml, &direct)) << "left to pugixml";
  b = outcome(read_isen_xml_dom, xml, &dom);
  EXPECT_EQ(a, b);
  if (direct && dom) {
    EXPECT_EQ(*direct, *dom);
    EXPECT_EQ(locations(*direct), locations(*dom));
  }
}

std::string wrap(const std::string& body, const std::string& decls = "") {
  return "<Model_Xml><IsenPropertiesSet>\n" + decls + "<sequence name=\"s\">\n" + body +
         "</sequence>\n<agent name=\"a\" start_sequence=\"s\"/>\n</IsenPropertiesSet></Model_Xml>\n";
}
const std::string kStart = "<state name=\"start\" type=\"INITIAL_STATE\"/>\n";

TEST(IsenXmlPaths, TheSeedsTable3ReadsTheSameBothWays) {
  expect_same_both_ways(read_file(std::string(MIDAS_SOURCE_DIR) + "/examples/sam/table3.xml"));
}

TEST(IsenXmlPaths, EntitiesCdataCommentsAndLineEndsReadTheSame) {
  expect_same_both_ways(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<!-- a comment -->\r\n"
      "<Model_Xml xmlns=\"http://www.Root.com/schema\">\r\n<IsenPropertiesSet xmlns='' name=\"a &amp; b\">\r\n"
      "<constant name=\"t\" type=\"string\" contents=\"tab\there&#10;line\r\nbreak &#x41;&#233;&#x20AC;&#x1F600; &lt;&gt;&apos;&quot; &nope; &#12 &\"/>\r\n"
      "<sequence name=\"s\"><!-- states -->\r\n"
      "<state name=\"start\" type=\"INITIAL_STATE\" note=\"n\">\r\n"
      "  <on_entry>\r\n    <action>\r\n  Log(Message=\"&lt;a&gt; &#x263A; \\\"q\\\"\")</action>"
      "<action><![CDATA[Log(Message=\"<raw> &amp;\r\n\")]]></action><action><!-- c -->B()</action>\r\n  </on_entry>\r\n"
      "  <on_event name=\"e\"><transition next_state=\"end\"/></on_event>\r\n"
      "</state>\r\n<state name='end' type='FINAL_STATE'></state>\r\n</sequence>\r\n"
      "<agent name=\"a\" start_sequence=\"s\" start_priority=\"3\" />\r\n</IsenPropertiesSet>\r\n</Model_Xml>\r\n<!-- after -->\n");
}

TEST(IsenXmlPaths, RefusalsReadTheSame) {
  const std::string cases[] = {
      "<Model_Xml/>\n",
      "<Other/>\n",
      "<Model_Xml a=\"1\">text<Other/><IsenPropertiesSet/><IsenPropertiesSet/></Model_Xml>",
      wrap("<state name=\"x\"/>\n"),
      wrap(kStart + "<state/>\n<state name=\"x\" type=\"BAD\" colour=\"red\">stray<on_enter/>"
                    "<on_entry a=\"1\">t<action/><action>A(<x/>)</action><action>A(1)</action>"
                    "<action>A()<![CDATA[]]></action><action><![CDATA[B(x=1)]]></action><other/></on_entry>"
                    "<on_condition><action>A()</action></on_condition>"
                    "<on_condition><condition>C()</condition><condition>D()</condition></on_condition>"
                    "<on_event name=\"e\"><transition/><transition next_state=\"nowhere\">t<x/></transition>"
                    "<transition next_state=\"x\"/></on_event></state>\n<state name=\"AllStates\"/><state name=\"AllStates\"/>\n",
           "<constant name=\"pi\" type=\"integer\" contents=\"3.14\"/>\n<constant type=\"float\">x<y/></constant>\n"
           "<variable name=\"v\" type=\"vector\" contents=\"(1,&#x32;)\" extra=\"e\"/>\n"),
      "<Model_Xml><IsenPropertiesSet>\n<sequence name=\"s\"/>\n"
      "<agent name=\"a\" start_sequence=\"t\" start_priority=\"high\">x</agent>\n<unknown/>\n"
      "</IsenPropertiesSet></Model_Xml>\n",
  };
  for (const auto& xml : cases) expect_same_both_ways(xml);
}

TEST(IsenXmlPaths, WhatTheDirectReadingLeavesToPugixml) {
  const std::string cases[] = {
      "",                                                                   // no root
      "<Model_Xml>\n  <IsenPropertiesSet>\n  </Model_Xml>\n",               // mismatched end tag
      "<Model_Xml>\n<IsenPropertiesSet a=b/>",                              // unquoted attribute
      "<!DOCTYPE x>\n<Model_Xml/>",                                         // a document type
      "<Model_Xml/>\n<Model_Xml/>\n",                                       // a second root
      "<Model_Xml>&#0;</Model_Xml>",                                        // a NUL character
      std::string("<Model_Xml>\0</Model_Xml>", 24),                         // a NUL byte
      "\xEF\xBB\xBF<Model_Xml/>",                                           // a byte-order mark
      "<Model_Xml><?pi x?></Model_Xml>",                                    // a processing instruction
      "<Model_Xml a = \"1\"/>",                                             // blanks around '='
      "<Model_Xml a=\"<\"/>",                                               // '<' in a value
      "<Model_Xml><IsenPropertiesSet></IsenPropertiesSet ></Model_Xml>",    // a blank in an end tag
      "<M\xC3\xA9/>",                                                       // a name beyond ASCII
  };
  for (const auto& xml : cases) {
    SCOPED_TRACE(xml);
    EXPECT_THROW(read_isen_xml_tokens(xml, "x.xml"), NeedsDom);
    EXPECT_EQ(outcome(read_isen_xml, xml), outcome(read_isen_xml_dom, xml));
  }
}

TEST(XmlTokens, EventsInDocumentOrder) {
  std::string xml = "<?xml version=\"1.0\"?>\n<a x=\"1\" y='a&amp;b\tc'>\n  <b/>text &lt;<!--c--> <c><![CDATA[<d>]]></c></a>\n";
  XmlTokens tokens(xml);
  std::string seen;
  XmlEvent e;
  for (tokens.next(e); e.kind != XmlEvent::Kind::EndOfDocument; tokens.next(e)) {
    seen += std::to_string(e.depth) + " ";
    if (e.kind == XmlEvent::Kind::Start) {
      seen += "<" + std::string(e.name) + "@" + std::to_string(e.at);
      for (const auto& a : e.attributes)
        seen += " " + std::string(a.name) + "@" + std::to_string(a.name_at) + "=" + std::string(a.value) + "@" +
                std::to_string(a.value_at);
    } else if (e.kind == XmlEvent::Kind::End) {
      seen += "</" + std::string(e.name);
    } else {
      seen += std::string(e.cdata ? "cdata " : "text ") + "'" + std::string(e.text) + "'@" + std::to_string(e.at);
    }
    seen += "\n";
  }
  EXPECT_EQ(seen,
            "1 <a@22 x@25=1@28 y@31=a&b c@34\n"
            "2 <b@48\n"
            "2 </b\n"
            "2 text 'text <'@52\n"
            "2 <c@70\n"
            "3 cdata '<d>'@82\n"
            "2 </c\n"
            "1 </a\n");
}

// The hint a sequence reserves its states by: "<state" up to the sequence's end tag, past the
// 16-byte blocks the count goes by, and not "<states" nor what follows the end.
TEST(XmlTokens, CountsTheChildrenAheadForReserving) {
  std::string states;
  for (int i = 0; i < 40; ++i) states += i % 3 ? "<state name=\"s\"/>" : "\n  <state\tname=\"t\"></state>";
  std::string xml = "<a><sequence name=\"x\">" + states + "<states/><!-- <state --></sequence><state/></a>";
  XmlTokens tokens(xml);
  XmlEvent e;
  do tokens.next(e);
  while (!(e.kind == XmlEvent::Kind::Start && e.name == "sequence"));
  EXPECT_EQ(tokens.count_children("state"), 41u);  // the one in the comment counts: a hint
  tokens.next(e);
  EXPECT_EQ(tokens.count_children("state"), 0u);  // inside the first <state>: up to its "</state", none
}

}  // namespace
}  // namespace midas::scenario
