#pragma once
// An XML document as a stream of events, the shape the ISEN reader walks: what pugixml's DOM holds
// (parsed with parse_default), in document order, without building the DOM. Two sources produce
// the same events: XmlTokens (xml_tokens.hpp) straight from the text, and DomEvents
// (dom_events.hpp) from pugixml's tree, for what XmlTokens leaves to pugixml.
#include <cstddef>
#include <span>
#include <string_view>

namespace midas::scenario {

struct XmlAttribute {
  std::string_view name;
  std::string_view value;  // decoded: entities replaced, tabs and line breaks made spaces
  std::size_t name_at = 0, value_at = 0;  // byte offsets in the source text
};

struct XmlEvent {
  enum class Kind { Start, End, Text, EndOfDocument };
  Kind kind = Kind::EndOfDocument;
  int depth = 0;           // Start, End: the element's depth (the root's is 1); Text: its parent's + 1
  std::string_view name;   // Start, End
  std::size_t at = 0;      // Start: offset of its '<'; Text: offset of its first byte in the source
  std::string_view text;   // Text: decoded (entities replaced, "\r\n" made "\n"); never blank PCDATA
  bool cdata = false;      // Text: a CDATA section, whose text has no entities
  std::span<const XmlAttribute> attributes;  // Start; the span and the texts last until the next event
};

// Thrown by XmlTokens for what it does not read itself: an XML syntax error, or a construct
// outside the subset it knows (DOCTYPE, entities it does not decode, text outside the root, ...).
// The reader then parses the text with pugixml, which reports the error or reads it as before.
struct NeedsDom {};

}  // namespace midas::scenario
