#include "scenario/isen_xml.hpp"

#include <array>
#include <cstring>
#include <optional>

#include <pugixml.hpp>

#include "scenario/check.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/source_text.hpp"
#include "scenario/values.hpp"

namespace midas::scenario {
namespace {

std::string quoted(std::string_view s) { return std::string(1, '\'').append(s).append(1, '\''); }
std::string tag(std::string_view name) { return std::string(1, '<').append(name).append(1, '>'); }

std::string_view kind_text(StateKind k) {
  switch (k) {
    case StateKind::Initial: return "INITIAL_STATE";
    case StateKind::Normal: return "NORMAL_STATE";
    case StateKind::Final: return "FINAL_STATE";
  }
  return "NORMAL_STATE";
}

std::optional<StateKind> parse_kind(std::string_view s) {
  if (s == "INITIAL_STATE") return StateKind::Initial;
  if (s == "NORMAL_STATE") return StateKind::Normal;
  if (s == "FINAL_STATE") return StateKind::Final;
  return std::nullopt;
}

// UTF-8 length of a code point written as &#N; or &#xN;.
std::size_t utf8_length(unsigned long cp) { return cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4; }

// How many bytes of `raw` (the source text of a node's value) pugixml turned into the first
// `decoded` bytes of the value: entities shrink, "\r\n" becomes "\n".
std::size_t raw_offset(std::string_view raw, std::size_t decoded, bool entities) {
  std::size_t r = 0, d = 0;
  while (d < decoded && r < raw.size()) {
    if (raw[r] == '\r' && r + 1 < raw.size() && raw[r + 1] == '\n') {
      r += 2;
      d += 1;
      continue;
    }
    if (entities && raw[r] == '&') {
      std::size_t semi = raw.find(';', r);
      if (semi != std::string_view::npos && semi - r <= 12) {
        std::string_view name = raw.substr(r + 1, semi - r - 1);
        std::size_t out = 0;
        if (name == "lt" || name == "gt" || name == "amp" || name == "quot" || name == "apos") {
          out = 1;
        } else if (name.size() > 1 && name[0] == '#') {
          bool hex = name[1] == 'x';
          std::string digits(name.substr(hex ? 2 : 1));
          char* end = nullptr;
          unsigned long cp = std::strtoul(digits.c_str(), &end, hex ? 16 : 10);
          if (!digits.empty() && end && *end == '\0') out = utf8_length(cp);
        }
        if (out > 0) {
          r = semi + 1;
          d += out;
          continue;
        }
      }
    }
    ++r;
    ++d;
  }
  return r;
}

class IsenReader {
 public:
  IsenReader(std::string_view text, const std::string& file)
      : source_(text), lines_(text, FileName(file)), buffer_(text) {}

  Scenario read() {
    // Parse in place so that every name and value points into buffer_ at its source offset. An
    // element's first text is kept in the element instead of a child node (parse_embed_pcdata): a
    // quarter fewer nodes in a plan's scenario, whose every <action> and <condition> holds a text.
    pugi::xml_parse_result parsed = doc_.load_buffer_inplace(
        buffer_.data(), buffer_.size(), pugi::parse_default | pugi::parse_embed_pcdata, pugi::encoding_utf8);
    if (!parsed) {
      auto off = static_cast<std::size_t>(parsed.offset);
      std::string message = syntax_message(parsed);
      if (parsed.status == pugi::status_end_element_mismatch) {
        std::size_t end = off;
        while (end < source_.size() && source_[end] != '>' && source_[end] != ' ' && source_[end] != '\n') ++end;
        message = "XML: closing tag </" + std::string(source_.substr(off, end - off)) +
                  "> does not match the element it closes";
      }
      throw InputError(Diagnostic{lines_.at(off), message});
    }

    pugi::xml_node root;
    for (pugi::xml_node n : doc_.children()) {
      if (n.type() == pugi::node_element) {
        if (root) report(at(n), "a second root element <" + std::string(n.name()) + ">; a file holds one <Model_Xml>");
        else root = n;
      } else if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
        report(at(n), "text outside the root element");
      }
    }
    if (!root) fail(lines_.at(0), "no root element: expected <Model_Xml>");
    if (std::strcmp(root.name(), "Model_Xml") != 0)
      fail(at(root), "the root element is <" + std::string(root.name()) + ">, expected <Model_Xml>");
    no_attributes(root);
    no_text(root);
    Scenario scenario;
    pugi::xml_node set;
    for (pugi::xml_node n : root.children()) {
      if (!element(n, "Model_Xml")) continue;
      if (is(n, "IsenPropertiesSet")) {
        if (set) report(at(n), "a second <IsenPropertiesSet>; <Model_Xml> holds one");
        else set = n;
      } else {
        unknown(n, "Model_Xml", "IsenPropertiesSet");
      }
    }
    if (!set) fail(at(root), "<Model_Xml> has no <IsenPropertiesSet>");
    properties(set, scenario);

    // The model's rules; those without a place in the file are put on <IsenPropertiesSet>. One
    // problem per place: a missing name already reported is not reported again as an empty one.
    std::size_t found = problems_.size();
    for (auto& d : check_scenario(scenario)) {
      if (d.where.line == 0) d.where = at(set);
      bool seen = false;
      for (std::size_t i = 0; i < found && !seen; ++i)
        seen = problems_[i].where.line == d.where.line && problems_[i].where.column == d.where.column;
      if (!seen) problems_.push_back(std::move(d));
    }
    if (!problems_.empty()) {
      sort_diagnostics(problems_);
      throw InputError(std::move(problems_));
    }
    return scenario;
  }

 private:
  static std::string syntax_message(const pugi::xml_parse_result& r) {
    switch (r.status) {
      case pugi::status_end_element_mismatch: return "XML: closing tag does not match the element it closes";
      case pugi::status_bad_end_element: return "XML: malformed closing tag";
      case pugi::status_bad_start_element: return "XML: malformed start tag";
      case pugi::status_bad_attribute: return "XML: malformed attribute (expected name=\"value\")";
      case pugi::status_unrecognized_tag: return "XML: unrecognised tag";
      case pugi::status_no_document_element: return "no root element: expected <Model_Xml>";
      default: return std::string("XML: ") + r.description();
    }
  }

  [[noreturn]] void fail(const SourceLocation& where, std::string message) {
    report(where, std::move(message));
    sort_diagnostics(problems_);
    throw InputError(std::move(problems_));
  }
  void report(const SourceLocation& where, std::string message) { problems_.push_back({where, std::move(message)}); }

  SourceLocation at_ptr(const char* p, std::size_t back = 0) const {
    const char* begin = buffer_.data();
    if (!p || p < begin || p > begin + buffer_.size()) return SourceLocation{lines_.file(), 0, 0};
    std::size_t off = static_cast<std::size_t>(p - begin);
    return lines_.at(off >= back ? off - back : off);
  }
  SourceLocation at(pugi::xml_node n) const {
    if (n.type() == pugi::node_element) return at_ptr(n.name(), 1);  // the '<'
    return at_ptr(n.value());
  }
  SourceLocation at(pugi::xml_attribute a) const { return at_ptr(a.name()); }
  SourceLocation value_at(pugi::xml_attribute a) const { return at_ptr(a.value()); }

  // Element and attribute names are short: comparing inline beats a call to strcmp per test.
  static bool same(const char* a, const char* b) {
    while (*a && *a == *b) ++a, ++b;
    return *a == *b;
  }
  static bool is(pugi::xml_node n, const char* name) { return same(n.name(), name); }

  // True for an element child; reports stray text, skips comments and processing instructions.
  bool element(pugi::xml_node n, const char* parent) {
    pugi::xml_node_type type = n.type();
    if (type == pugi::node_element) return true;
    if (type == pugi::node_pcdata || type == pugi::node_cdata) stray_text(n.value(), parent);
    return false;
  }
  // Reports the text an element holds before its first child (see parse_embed_pcdata above),
  // where only elements belong.
  void no_text(pugi::xml_node n) {
    const char* text = n.value();
    if (*text) stray_text(text, n.name());
  }
  void stray_text(const char* value, const char* parent) {
    std::string_view text = value;
    std::size_t first = text.find_first_not_of(" \t\r\n");
    std::size_t last = text.find_last_not_of(" \t\r\n");
    text = first == std::string_view::npos ? std::string_view{} : text.substr(first, last - first + 1);
    std::string shown = text.size() > 30 ? std::string(text.substr(0, 27)) + "..." : std::string(text);
    report(at_ptr(value + (first == std::string_view::npos ? 0 : first)),
           "unexpected text " + quoted(shown) + " in " + tag(parent));
  }

  void unknown(pugi::xml_node n, const char* parent, const char* expected) {
    report(at(n), "unknown element <" + std::string(n.name()) + "> in <" + parent + "> (expected " + expected + ")");
  }

  void no_children(pugi::xml_node n) {
    no_text(n);
    for (pugi::xml_node c : n.children())
      if (element(c, n.name())) report(at(c), tag(n.name()) + " holds no elements, found " + tag(c.name()));
  }

  // Reports every attribute of `n` not in `names`, and returns those found in the order of
  // `names` (a null attribute when absent): one walk over the attributes instead of one look-up
  // per name. The first of repeated attributes counts, as with pugixml's attribute().
  template <std::size_t N>
  std::array<pugi::xml_attribute, N> allow_attributes(pugi::xml_node n, const char* const (&names)[N]) {
    std::array<pugi::xml_attribute, N> found;
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
      const char* raw = a.name();
      std::size_t k = 0;
      while (k < N && !same(raw, names[k])) ++k;
      if (k < N) {
        if (!found[k]) found[k] = a;
        continue;
      }
      unknown_attribute(n, a, names, N);
    }
    return found;
  }
  void no_attributes(pugi::xml_node n) {
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) unknown_attribute(n, a, nullptr, 0);
  }
  void unknown_attribute(pugi::xml_node n, pugi::xml_attribute a, const char* const* names, std::size_t count) {
    std::string_view name = a.name();
    if (name == "xmlns" || name.substr(0, 6) == "xmlns:") return;
    std::string list;
    for (std::size_t k = 0; k < count; ++k) list += std::string(list.empty() ? "" : ", ") + names[k];
    report(at(a), "unknown attribute " + std::string(name) + " on <" + n.name() + ">" +
                      (list.empty() ? std::string(" (it takes none)") : " (expected " + list + ")"));
  }

  // Sets `out` to the attribute's value, or reports it missing. `context` names the owner in the
  // message ("of state 'x'"); built only when the attribute is missing.
  void required(pugi::xml_node n, pugi::xml_attribute a, const char* attr, std::string& out,
                const std::string* context = nullptr, const char* context_kind = nullptr) {
    if (a) {
      out = a.value();
      return;
    }
    std::string what = context ? std::string(" ") + context_kind + " " + quoted(*context) : std::string();
    report(at(n), tag(n.name()) + what + " needs a " + attr + " attribute");
  }

  void properties(pugi::xml_node set, Scenario& scenario) {
    auto [name] = allow_attributes(set, {"name"});
    scenario.name = name.value();
    no_text(set);
    for (pugi::xml_node n : set.children()) {
      if (!element(n, "IsenPropertiesSet")) continue;
      if (is(n, "constant") || is(n, "variable")) scenario.variables.push_back(variable(n));
      else if (is(n, "sequence")) sequence(n, scenario.sequences.emplace_back());
      else if (is(n, "agent")) scenario.agents.push_back(agent(n));
      else unknown(n, "IsenPropertiesSet", "constant, variable, sequence or agent");
    }
  }

  Variable variable(pugi::xml_node n) {
    Variable v;
    v.constant = is(n, "constant");
    v.where = at(n);
    const char* what = v.constant ? "constant" : "variable";
    auto [name, type, contents] = allow_attributes(n, {"name", "type", "contents"});
    no_children(n);
    required(n, name, "name", v.name);
    std::string label = std::string(what) + " " + quoted(v.name);
    if (!type) {
      report(at(n), label + " needs a type attribute (integer, boolean, string or vector)");
      v.initial = default_value(v.type);
      return v;
    }
    auto t = parse_type_name(type.value());
    if (!t) {
      report(value_at(type), "unknown type " + quoted(type.value()) + " of " + label +
                                 " (expected integer, boolean, string or vector)");
      v.initial = default_value(v.type);
      return v;
    }
    v.type = *t;
    v.initial = default_value(v.type);
    if (!contents) {
      if (v.constant) report(at(n), label + " needs a contents attribute");
      return v;
    }
    std::string why;
    auto value = parse_contents(contents.value(), v.type, why);
    if (!value) {
      report(value_at(contents), "the contents of " + label + " do not fit its type " + std::string(type_name(v.type)) +
                                     ": " + why);
      return v;
    }
    v.initial = std::move(*value);
    return v;
  }

  // Reads the handler call held as text by <action> or <condition> into `out`, which is left as it
  // was when there is none (reported).
  bool call(pugi::xml_node n, HandlerCall& out) {
    no_attributes(n);
    // The text is the element's own (parse_embed_pcdata) unless it starts with a CDATA section;
    // more text after it (split by a CDATA section or an element) is refused.
    const char* p = n.value();
    bool entities = true;  // PCDATA: pugixml decoded its entities
    int pieces = *p ? 1 : 0;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      pugi::xml_node_type type = c.type();
      if (type == pugi::node_pcdata || type == pugi::node_cdata) {
        if (pieces++ == 0) {
          p = c.value();
          entities = type == pugi::node_pcdata;
        }
      } else if (type == pugi::node_element) {
        report(at(c), "<" + std::string(n.name()) + "> holds a handler call as text, not an element <" + c.name() + ">");
        return false;
      }
    }
    if (pieces == 0) {
      report(at(n), "empty <" + std::string(n.name()) + ">: expected a handler call such as Name(arg=value)");
      return false;
    }
    if (pieces > 1) {
      report(at(n), "<" + std::string(n.name()) + "> is split in pieces; write the handler call as one text");
      return false;
    }
    std::string_view value = p;
    std::size_t off = static_cast<std::size_t>(p - buffer_.data());
    bool in_buffer = p >= buffer_.data() && off <= buffer_.size();
    std::string_view raw = in_buffer ? source_.substr(off) : std::string_view{};
    auto locate = [&](std::size_t decoded) {
      return in_buffer ? lines_.at(off + raw_offset(raw, decoded, entities)) : at(n);
    };
    try {
      out = parse_handler_call(value);
      std::size_t first = value.find_first_not_of(" \t\r\n");
      out.where = locate(first == std::string_view::npos ? 0 : first);
      return true;
    } catch (const HandlerCallError& e) {
      report(locate(e.offset()), e.what());
      return false;
    }
  }

  void calls(pugi::xml_node block, std::vector<HandlerCall>& out) {
    no_attributes(block);
    no_text(block);
    for (pugi::xml_node n = block.first_child(); n; n = n.next_sibling()) {
      if (!element(n, block.name())) continue;
      if (is(n, "action")) {
        if (!call(n, out.emplace_back())) out.pop_back();
      } else {
        unknown(n, block.name(), "action");
      }
    }
  }

  void trigger(pugi::xml_node n, const std::string& state, Trigger& t) {
    t.where = at(n);
    bool event = is(n, "on_event");
    t.kind = event ? Trigger::Kind::Event : Trigger::Kind::Condition;
    if (event) {
      auto [name, note] = allow_attributes(n, {"name", "note"});
      required(n, name, "name", t.event, &state, "of state");
      if (note) t.note = note.value();
    } else {
      auto [note] = allow_attributes(n, {"note"});
      if (note) t.note = note.value();
    }
    no_text(n);
    bool has_condition = false, has_transition = false;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (!element(c, n.name())) continue;
      const char* child = c.name();
      if (same(child, "action")) {
        if (!call(c, t.actions.emplace_back())) t.actions.pop_back();
      } else if (same(child, "transition")) {
        if (has_transition) {
          report(at(c), "a second <transition> in one <" + std::string(n.name()) + ">; a trigger leads to one state");
          continue;
        }
        has_transition = true;
        auto [next, note] = allow_attributes(c, {"next_state", "note"});
        no_children(c);
        if (!next) {
          report(at(c), "<transition> needs a next_state attribute");
        } else {
          t.next_state = next.value();
          t.next_state_where = value_at(next);
        }
        if (note) t.note = note.value();
      } else if (!event && same(child, "condition")) {
        if (has_condition) {
          report(at(c), "a second <condition> in one <on_condition>; write one condition per on_condition");
          continue;
        }
        has_condition = true;
        if (!call(c, t.condition)) t.condition.handler = "Unreadable";  // reported already; keeps the checker quiet
      } else {
        unknown(c, n.name(), event ? "action or transition" : "condition, action or transition");
      }
    }
    if (!event && !has_condition)
      report(at(n), "<on_condition> of state " + quoted(state) + " needs a <condition> (a handler call returning BOOLEAN)");
  }

  void state(pugi::xml_node n, State& st) {
    st.where = at(n);
    auto [name, type, note] = allow_attributes(n, {"name", "type", "note"});
    required(n, name, "name", st.name);
    if (note) st.note = note.value();
    if (type) {
      if (auto k = parse_kind(type.value())) st.kind = *k;
      else
        report(value_at(type), "unknown state type " + quoted(type.value()) + " of state " + quoted(st.name) +
                                   " (expected INITIAL_STATE, NORMAL_STATE or FINAL_STATE)");
    }
    no_text(n);
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (!element(c, "state")) continue;
      const char* child = c.name();
      if (same(child, "on_entry")) calls(c, st.on_entry);
      else if (same(child, "on_do")) calls(c, st.on_do);
      else if (same(child, "on_exit")) calls(c, st.on_exit);
      else if (same(child, "on_event") || same(child, "on_condition")) trigger(c, st.name, st.triggers.emplace_back());
      else unknown(c, "state", "on_entry, on_do, on_exit, on_event or on_condition");
    }
  }

  void sequence(pugi::xml_node n, Sequence& seq) {
    seq.where = at(n);
    auto [name] = allow_attributes(n, {"name"});
    required(n, name, "name", seq.name);
    // A plan's sequence may hold 100,000 states: size the vector once instead of moving them all
    // each time it grows.
    // Each state is read in its place in the vector, and moved out again if it is AllStates. The
    // children are counted by their nodes' type, not their names: the names lie in the text, and
    // reading 100,000 of them scattered over it was a cache miss each.
    no_text(n);
    std::size_t states = 0;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) states += c.type() == pugi::node_element;
    seq.states.reserve(states);
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (!element(c, "sequence")) continue;
      if (!is(c, "state")) {
        unknown(c, "sequence", "state");
        continue;
      }
      State& st = seq.states.emplace_back();
      state(c, st);
      if (st.name != kAllStates) continue;
      if (seq.all_states)
        report(st.where, "a second AllStates in sequence " + quoted(seq.name) + " (the first is at line " +
                             std::to_string(seq.all_states->where.line) + ")");
      else
        seq.all_states = std::move(st);
      seq.states.pop_back();
    }
  }

  Agent agent(pugi::xml_node n) {
    Agent a;
    a.where = at(n);
    auto [name, start_sequence, p] = allow_attributes(n, {"name", "start_sequence", "start_priority"});
    no_children(n);
    required(n, name, "name", a.name);
    required(n, start_sequence, "start_sequence", a.start_sequence, &a.name, "of agent");
    if (p) {
      auto v = parse_integer(p.value());
      if (!v || *v < -1000000 || *v > 1000000)
        report(value_at(p), "start_priority " + quoted(p.value()) + " of agent " + quoted(a.name) + " is not an integer");
      else
        a.start_priority = static_cast<int>(*v);
    }
    return a;
  }

  std::string_view source_;
  LineIndex lines_;
  std::string buffer_;  // parsed in place by doc_, which points into it
  pugi::xml_document doc_;
  std::vector<Diagnostic> problems_;
};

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
  // Markup characters become entities; so do the characters that reading would change
  // (attribute normalisation turns tabs and line breaks into spaces, end-of-line handling turns
  // "\r" into "\n"). Runs of plain characters are copied at once.
  void escape(std::string_view s, bool attribute) {
    std::size_t run = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      auto u = static_cast<unsigned char>(s[i]);
      const char* entity = nullptr;
      if (u == '&') entity = "&amp;";
      else if (u == '<') entity = "&lt;";
      else if (u == '>') entity = "&gt;";
      else if (u == '"' && attribute) entity = "&quot;";
      else if (u >= 0x20 || (!attribute && (u == '\n' || u == '\t'))) continue;
      out_.append(s.substr(run, i - run));
      if (entity) out_ += entity;
      else out_.append("&#").append(std::to_string(u)).append(1, ';');
      run = i + 1;
    }
    out_.append(s.substr(run));
  }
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

void write_calls(XmlOut& x, const char* block, const std::vector<HandlerCall>& calls) {
  if (calls.empty()) return;
  x.open(block);
  for (const auto& c : calls) x.text_element("action", print_handler_call(c));
  x.close();
}

void write_state(XmlOut& x, const State& st) {
  x.open("state");
  x.attr("name", st.name);
  x.attr("type", kind_text(st.kind));
  if (!st.note.empty()) x.attr("note", st.note);
  write_calls(x, "on_entry", st.on_entry);
  write_calls(x, "on_do", st.on_do);
  write_calls(x, "on_exit", st.on_exit);
  for (const auto& t : st.triggers) {
    bool event = t.kind == Trigger::Kind::Event;
    x.open(event ? "on_event" : "on_condition");
    if (event) x.attr("name", t.event);
    if (!t.note.empty() && t.next_state.empty()) x.attr("note", t.note);
    if (!event) x.text_element("condition", print_handler_call(t.condition));
    for (const auto& a : t.actions) x.text_element("action", print_handler_call(a));
    if (!t.next_state.empty()) {
      x.open("transition");
      if (!t.note.empty()) x.attr("note", t.note);
      x.attr("next_state", t.next_state);
      x.close();
    }
    x.close();
  }
  x.close();
}

}  // namespace

Scenario read_isen_xml(std::string_view text, const std::string& filename) { return IsenReader(text, filename).read(); }

std::string write_isen_xml(const Scenario& s) {
  std::size_t states = 0;
  for (const auto& seq : s.sequences) states += seq.states.size() + 1;
  XmlOut x(4096 + 1024 * states);
  x.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  x.open("Model_Xml");
  x.attr("xmlns", kIsenNamespace);
  x.open("IsenPropertiesSet");
  x.attr("xmlns", "");
  if (!s.name.empty()) x.attr("name", s.name);
  for (const auto& v : s.variables) {
    x.open(v.constant ? "constant" : "variable");
    x.attr("name", v.name);
    x.attr("type", type_name(v.type));
    x.attr("contents", contents_text(v.initial));
    x.close();
  }
  for (const auto& seq : s.sequences) {
    x.open("sequence");
    x.attr("name", seq.name);
    if (seq.all_states) write_state(x, *seq.all_states);
    for (const auto& st : seq.states) write_state(x, st);
    x.close();
  }
  for (const auto& a : s.agents) {
    x.open("agent");
    x.attr("name", a.name);
    x.attr("start_sequence", a.start_sequence);
    x.attr("start_priority", std::to_string(a.start_priority));
    x.close();
  }
  x.close();
  x.close();
  return x.take();
}

}  // namespace midas::scenario
