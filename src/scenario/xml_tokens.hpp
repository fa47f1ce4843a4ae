#pragma once
// Reads the XML of ISEN files straight from the text, one event at a time, with no DOM: for a
// 100,000-state scenario pugixml's DOM and the copy it parses in place were some 70 MB, and the
// first load in a process spent most of its time on the kernel giving it those pages.
//
// The subset read: an optional <?xml ...?> declaration at the very start, one root element,
// elements with attributes in quotes, text with the entities &lt; &gt; &amp; &quot; &apos; &#N;
// &#xN;, CDATA sections and comments. Anything else, and every syntax error, throws NeedsDom: the
// reader then leaves the text to pugixml, so that errors keep pugixml's messages and places, and
// a construct pugixml accepts is still read. What this reads, it reads as pugixml does
// (parse_default): the fuzzer compares the two.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/xml_events.hpp"

namespace midas::scenario {

class XmlTokens {
 public:
  explicit XmlTokens(std::string_view text);  // throws NeedsDom for a NUL byte or a byte-order mark

  void next(XmlEvent& e);  // throws NeedsDom

  // How many child elements named `child` the element whose start was the last event seems to
  // hold: counts "<child" up to the first "</" + the element's name. A hint for reserving, no
  // more (a comment or CDATA can fool it).
  std::size_t count_children(std::string_view child) const;

 private:
  bool text_event(XmlEvent& e);  // false: blank text, skipped
  void start_tag(XmlEvent& e);
  void end_tag(XmlEvent& e);
  std::size_t name_end(std::size_t from) const;  // throws NeedsDom when no name starts there
  std::string_view decode_text(std::size_t from, std::size_t to, bool entities);

  std::string_view t_;
  std::size_t pos_ = 0;
  std::vector<std::string_view> open_;  // names of the open elements
  std::string_view last_start_;         // name of the last element started
  bool pending_end_ = false;            // the last start tag closed itself: its end comes next
  bool root_done_ = false;
  std::vector<XmlAttribute> attributes_;
  std::string attribute_text_;  // decoded attribute values that differ from their source
  std::string text_;            // decoded text that differs from its source
};

}  // namespace midas::scenario
