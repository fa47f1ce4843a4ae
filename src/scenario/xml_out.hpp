#pragma once
// XML written straight into one string (no DOM), for the scenario's writers (ISEN XML, SCXML).
#include <string>
#include <string_view>
#include <vector>

#include "common/xml_escape.hpp"

namespace midas::scenario {

// Writes XML straight into one string (no DOM): a 1,000-state scenario is about 1 MB, and
// building pugixml nodes for it cost more than the rest of the translation. The layout is
// pugixml's: two-space indent, `<e a="v" />` for an empty element, text inline.
class XmlOut {
 public:
  explicit XmlOut(std::size_t estimate) { out_.reserve(estimate); }

  void open(const char* name) {
    close_start_tag(false);
    out_.append(2 * static_cast<std::size_t>(depth_), ' ').append(1, '<').append(name);
    open_.push_back(name);
    has_children_.push_back(false);
    ++depth_;
    in_start_tag_ = true;
  }
  void attr(const char* name, std::string_view value) {
    out_.append(1, ' ').append(name).append("=\"");
    escape(value, true);
    out_ += '"';
  }
  // <name>text</name> as one line.
  void text_element(const char* name, std::string_view text) {
    close_start_tag(false);
    out_.append(2 * static_cast<std::size_t>(depth_), ' ').append(1, '<').append(name).append(1, '>');
    escape(text, false);
    out_.append("</").append(name).append(">\n");
    if (!has_children_.empty()) has_children_.back() = true;
  }
  void close() {
    --depth_;
    if (in_start_tag_) {
      out_ += " />\n";
      in_start_tag_ = false;
    } else {
      out_.append(2 * static_cast<std::size_t>(depth_), ' ').append("</").append(open_.back()).append(">\n");
    }
    open_.pop_back();
    has_children_.pop_back();
  }
  std::string take() { return std::move(out_); }
  void raw(std::string_view s) { out_ += s; }

 private:
  void escape(std::string_view s, bool attribute) { append_xml_escaped(out_, s, attribute); }
  void close_start_tag(bool) {
    if (!in_start_tag_) return;
    out_ += ">\n";
    in_start_tag_ = false;
    if (!has_children_.empty()) has_children_.back() = true;
  }

  std::string out_;
  std::vector<const char*> open_;
  std::vector<bool> has_children_;
  int depth_ = 0;
  bool in_start_tag_ = false;
};

}  // namespace midas::scenario
