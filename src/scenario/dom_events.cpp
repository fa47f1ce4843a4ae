#include "scenario/dom_events.hpp"

namespace midas::scenario {

DomEvents::DomEvents(pugi::xml_node root, const char* buffer) : buffer_(buffer), node_(root), root_(root) {}

void DomEvents::advance(pugi::xml_node from) {
  if (from == root_) {
    done_ = true;
  } else if (pugi::xml_node sibling = from.next_sibling()) {
    node_ = sibling;
    leaving_ = false;
  } else {
    node_ = from.parent();
    leaving_ = true;
  }
}

void DomEvents::next(XmlEvent& e) {
  if (value_next_) {
    value_next_ = false;
    e.kind = XmlEvent::Kind::Text;
    e.depth = depth_ + 1;
    e.text = last_start_.value();
    e.at = offset(last_start_.value());
    e.cdata = false;
    return;
  }
  for (;;) {
    if (done_ || !node_) {
      e.kind = XmlEvent::Kind::EndOfDocument;
      return;
    }
    pugi::xml_node n = node_;
    if (leaving_) {
      e.kind = XmlEvent::Kind::End;
      e.depth = depth_--;
      e.name = n.name();
      advance(n);
      return;
    }
    pugi::xml_node_type type = n.type();
    if (type == pugi::node_element) {
      attributes_.clear();
      for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute())
        attributes_.push_back({a.name(), a.value(), offset(a.name()), offset(a.value())});
      e.kind = XmlEvent::Kind::Start;
      e.depth = ++depth_;
      e.name = n.name();
      e.at = offset(n.name()) - 1;  // the '<'
      e.attributes = attributes_;
      last_start_ = n;
      value_next_ = *n.value() != '\0';
      if (pugi::xml_node child = n.first_child()) node_ = child;
      else leaving_ = true;
      return;
    }
    if (type == pugi::node_pcdata || type == pugi::node_cdata) {
      e.kind = XmlEvent::Kind::Text;
      e.depth = depth_ + 1;
      e.text = n.value();
      e.at = offset(n.value());
      e.cdata = type == pugi::node_cdata;
      advance(n);
      return;
    }
    advance(n);
  }
}

std::size_t DomEvents::count_children(std::string_view) const {
  std::size_t n = 0;
  for (pugi::xml_node c = last_start_.first_child(); c; c = c.next_sibling()) n += c.type() == pugi::node_element;
  return n;
}

}  // namespace midas::scenario
