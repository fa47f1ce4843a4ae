#pragma once
// The events of xml_events.hpp read off pugixml's tree: the ISEN reader's way for what XmlTokens
// leaves to pugixml. The text must have been parsed in place (so that every name and value lies
// at its source offset in `buffer`) with parse_default | parse_embed_pcdata.
#include <cstddef>
#include <vector>

#include <pugixml.hpp>

#include "scenario/xml_events.hpp"

namespace midas::scenario {

class DomEvents {
 public:
  // The events of `root` and what it holds, then EndOfDocument.
  DomEvents(pugi::xml_node root, const char* buffer);

  void next(XmlEvent& e);

  // How many child elements the element whose start was the last event holds (all of them,
  // whatever their name: a hint for reserving, as XmlTokens::count_children).
  std::size_t count_children(std::string_view child) const;

 private:
  std::size_t offset(const char* p) const { return static_cast<std::size_t>(p - buffer_); }
  void advance(pugi::xml_node from);  // to the node after `from`: its next sibling, or its parent's end

  const char* buffer_;
  pugi::xml_node node_, root_, last_start_;
  bool leaving_ = false;     // node_ is an element whose children are done: its end comes next
  bool value_next_ = false;  // the text last_start_ holds in itself (parse_embed_pcdata) comes next
  bool done_ = false;
  int depth_ = 0;
  std::vector<XmlAttribute> attributes_;
};

}  // namespace midas::scenario
