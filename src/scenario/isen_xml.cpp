#include "scenario/isen_xml.hpp"

#include <array>
#include <cstring>
#include <optional>
#include <span>

#include <pugixml.hpp>

#include "common/huge_pages.hpp"
#include "scenario/check.hpp"
#include "scenario/dom_events.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/source_text.hpp"
#include "scenario/values.hpp"
#include "scenario/xml_events.hpp"
#include "scenario/xml_tokens.hpp"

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

// What the reader keeps of an element: its name, where its '<' stands and its depth, and its
// attributes, which last only while its start is the last event read.
struct Element {
  std::string_view name;
  std::size_t at = 0;
  int depth = 0;
  std::span<const XmlAttribute> attributes;
};

Element element_of(const XmlEvent& e) { return {e.name, e.at, e.depth, e.attributes}; }

// Element and attribute names are tested against several in turn: lengths first, which tells
// most apart (on_entry, on_do, on_exit, on_event, on_condition) without looking at a letter.
bool same(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()) == 0;
}

// Builds the Scenario from a stream of XML events (xml_events.hpp), reporting every problem at
// its place. `Events` is XmlTokens (the text read directly) or DomEvents (pugixml's tree).
template <class Events>
class IsenReader {
 public:
  IsenReader(Events& events, std::string_view source, const LineIndex& lines, std::vector<Diagnostic> problems)
      : events_(events), source_(source), lines_(lines), problems_(std::move(problems)) {}

  Scenario read() {
    Scenario scenario;
    bool stopped = false;
    try {
      root(scenario);
    } catch (const Stop&) {
      stopped = true;
    }
    // The rest of the text is read even after a problem that stops the reading: an XML syntax
    // error anywhere comes first (XmlTokens leaves it to pugixml, which reports it alone).
    XmlEvent e;
    do events_.next(e);
    while (e.kind != XmlEvent::Kind::EndOfDocument);
    if (stopped) {
      sort_diagnostics(problems_);
      throw InputError(std::move(problems_));
    }

    // The model's rules; those without a place in the file are put on <IsenPropertiesSet>. One
    // problem per place: a missing name already reported is not reported again as an empty one.
    std::size_t found = problems_.size();
    for (auto& d : check_scenario(scenario)) {
      if (d.where.line == 0) d.where = lines_.at(set_at_);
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
  struct Stop {};  // a problem after which the file cannot be read on

  void root(Scenario& scenario) {
    XmlEvent e;
    events_.next(e);
    if (e.kind != XmlEvent::Kind::Start) fail(lines_.at(0), "no root element: expected <Model_Xml>");
    Element root = element_of(e);
    if (!same(root.name, "Model_Xml"))
      fail(at(root), "the root element is <" + std::string(root.name) + ">, expected <Model_Xml>");
    no_attributes(root);
    bool has_set = false;
    while (child(root, e)) {
      if (e.kind == XmlEvent::Kind::Text) {
        stray_text(e, "Model_Xml");
      } else if (same(e.name, "IsenPropertiesSet")) {
        if (has_set) {
          report(at(e), "a second <IsenPropertiesSet>; <Model_Xml> holds one");
        } else {
          has_set = true;
          set_at_ = e.at;
          properties(element_of(e), scenario);
        }
      } else {
        unknown(e, "Model_Xml", "IsenPropertiesSet");
      }
    }
    if (!has_set) fail(at(root), "<Model_Xml> has no <IsenPropertiesSet>");
  }

  // The next child of `parent`, an element or a text: false at the parent's end. What is left of
  // a child element that was not read (an unknown one, say) is skipped.
  bool child(const Element& parent, XmlEvent& e) {
    for (;;) {
      events_.next(e);
      if (e.kind == XmlEvent::Kind::EndOfDocument || (e.kind == XmlEvent::Kind::End && e.depth == parent.depth))
        return false;
      if (e.depth == parent.depth + 1 && e.kind != XmlEvent::Kind::End) return true;
    }
  }

  [[noreturn]] void fail(const SourceLocation& where, std::string message) {
    report(where, std::move(message));
    throw Stop{};
  }
  void report(const SourceLocation& where, std::string message) { problems_.push_back({where, std::move(message)}); }

  SourceLocation at(const Element& n) const { return lines_.at(n.at); }
  SourceLocation at(const XmlEvent& n) const { return lines_.at(n.at); }
  SourceLocation at(const XmlAttribute& a) const { return lines_.at(a.name_at); }
  SourceLocation value_at(const XmlAttribute& a) const { return lines_.at(a.value_at); }

  // Text where only elements belong.
  void stray_text(const XmlEvent& e, std::string_view parent) {
    std::string_view text = e.text;
    std::size_t first = text.find_first_not_of(" \t\r\n");
    std::size_t last = text.find_last_not_of(" \t\r\n");
    text = first == std::string_view::npos ? std::string_view{} : text.substr(first, last - first + 1);
    std::string shown = text.size() > 30 ? std::string(text.substr(0, 27)) + "..." : std::string(text);
    report(lines_.at(e.at + (first == std::string_view::npos ? 0 : first)),
           "unexpected text " + quoted(shown) + " in " + tag(parent));
  }

  void unknown(const XmlEvent& n, std::string_view parent, const char* expected) {
    report(at(n), "unknown element <" + std::string(n.name) + "> in " + tag(parent) + " (expected " + expected + ")");
  }

  void no_children(const Element& n) {
    XmlEvent c;
    while (child(n, c)) {
      if (c.kind == XmlEvent::Kind::Text) stray_text(c, n.name);
      else report(at(c), tag(n.name) + " holds no elements, found " + tag(c.name));
    }
  }

  // Reports every attribute of `n` not in `names`, and returns those found in the order of
  // `names` (null when absent): one walk over the attributes instead of one look-up per name.
  // The first of repeated attributes counts, as with pugixml's attribute().
  template <std::size_t N>
  std::array<const XmlAttribute*, N> allow_attributes(const Element& n, const std::string_view (&names)[N]) {
    std::array<const XmlAttribute*, N> found{};
    for (const XmlAttribute& a : n.attributes) {
      std::size_t k = 0;
      while (k < N && !same(a.name, names[k])) ++k;
      if (k < N) {
        if (!found[k]) found[k] = &a;
        continue;
      }
      unknown_attribute(n, a, names, N);
    }
    return found;
  }
  void no_attributes(const Element& n) {
    for (const XmlAttribute& a : n.attributes) unknown_attribute(n, a, nullptr, 0);
  }
  void unknown_attribute(const Element& n, const XmlAttribute& a, const std::string_view* names, std::size_t count) {
    std::string_view name = a.name;
    if (name == "xmlns" || name.substr(0, 6) == "xmlns:") return;
    std::string list;
    for (std::size_t k = 0; k < count; ++k) list.append(list.empty() ? "" : ", ").append(names[k]);
    report(at(a), "unknown attribute " + std::string(name) + " on " + tag(n.name) +
                      (list.empty() ? std::string(" (it takes none)") : " (expected " + list + ")"));
  }

  // Sets `out` to the attribute's value, or reports it missing. `context` names the owner in the
  // message ("of state 'x'"); built only when the attribute is missing.
  void required(const Element& n, const XmlAttribute* a, const char* attr, std::string& out,
                const std::string* context = nullptr, const char* context_kind = nullptr) {
    if (a) {
      out = a->value;
      return;
    }
    std::string what = context ? std::string(" ") + context_kind + " " + quoted(*context) : std::string();
    report(at(n), tag(n.name) + what + " needs a " + attr + " attribute");
  }

  void properties(const Element& set, Scenario& scenario) {
    auto [name] = allow_attributes(set, {"name"});
    if (name) scenario.name = name->value;
    XmlEvent c;
    while (child(set, c)) {
      if (c.kind == XmlEvent::Kind::Text) stray_text(c, "IsenPropertiesSet");
      else if (same(c.name, "constant") || same(c.name, "variable")) scenario.variables.push_back(variable(element_of(c)));
      else if (same(c.name, "sequence")) sequence(element_of(c), scenario.sequences.emplace_back());
      else if (same(c.name, "agent")) scenario.agents.push_back(agent(element_of(c)));
      else unknown(c, "IsenPropertiesSet", "constant, variable, sequence or agent");
    }
  }

  Variable variable(const Element& n) {
    Variable v;
    v.constant = same(n.name, "constant");
    v.where = at(n);
    variable_attributes(n, v);
    no_children(n);  // after the attributes, which last only until the next event
    return v;
  }
  void variable_attributes(const Element& n, Variable& v) {
    const char* what = v.constant ? "constant" : "variable";
    auto [name, type, contents] = allow_attributes(n, {"name", "type", "contents"});
    required(n, name, "name", v.name);
    std::string label = std::string(what) + " " + quoted(v.name);
    if (!type) {
      report(at(n), label + " needs a type attribute (integer, boolean, string or vector)");
      v.initial = default_value(v.type);
      return;
    }
    auto t = parse_type_name(type->value);
    if (!t) {
      report(value_at(*type), "unknown type " + quoted(type->value) + " of " + label +
                                  " (expected integer, boolean, string or vector)");
      v.initial = default_value(v.type);
      return;
    }
    v.type = *t;
    v.initial = default_value(v.type);
    if (!contents) {
      if (v.constant) report(at(n), label + " needs a contents attribute");
      return;
    }
    std::string why;
    auto value = parse_contents(contents->value, v.type, why);
    if (!value) {
      report(value_at(*contents), "the contents of " + label + " do not fit its type " +
                                      std::string(type_name(v.type)) + ": " + why);
      return;
    }
    v.initial = std::move(*value);
  }

  // Reads the handler call held as text by <action> or <condition> into `out`, which is left as it
  // was when there is none (reported).
  bool call(const Element& n, HandlerCall& out) {
    no_attributes(n);
    // One text, PCDATA or CDATA; more text after it (split by a CDATA section, a comment or an
    // element) is refused.
    int pieces = 0;
    bool entities = true;  // PCDATA: its entities were decoded
    std::size_t text_at = 0;
    // The text as the events give it, not copied: it lasts until the next text event, and the
    // call holds one (a second is refused below without reading either).
    std::string_view value;
    XmlEvent c;
    while (child(n, c)) {
      if (c.kind == XmlEvent::Kind::Text) {
        if (pieces++ == 0) {
          value = c.text;
          text_at = c.at;
          entities = !c.cdata;
        }
        continue;
      }
      report(at(c), "<" + std::string(n.name) + "> holds a handler call as text, not an element <" +
                        std::string(c.name) + ">");
      return false;
    }
    if (pieces == 0) {
      report(at(n), "empty <" + std::string(n.name) + ">: expected a handler call such as Name(arg=value)");
      return false;
    }
    if (pieces > 1) {
      report(at(n), "<" + std::string(n.name) + "> is split in pieces; write the handler call as one text");
      return false;
    }
    std::string_view raw = source_.substr(text_at);
    auto locate = [&](std::size_t decoded) { return lines_.at(text_at + raw_offset(raw, decoded, entities)); };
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

  void calls(const Element& block, std::vector<HandlerCall>& out) {
    no_attributes(block);
    XmlEvent c;
    while (child(block, c)) {
      if (c.kind == XmlEvent::Kind::Text) {
        stray_text(c, block.name);
      } else if (same(c.name, "action")) {
        if (!call(element_of(c), out.emplace_back())) out.pop_back();
      } else {
        unknown(c, block.name, "action");
      }
    }
  }

  void trigger(const Element& n, const std::string& state, Trigger& t) {
    t.where = at(n);
    bool event = same(n.name, "on_event");
    t.kind = event ? Trigger::Kind::Event : Trigger::Kind::Condition;
    if (event) {
      auto [name, note] = allow_attributes(n, {"name", "note"});
      required(n, name, "name", t.event, &state, "of state");
      if (note) t.note = note->value;
    } else {
      auto [note] = allow_attributes(n, {"note"});
      if (note) t.note = note->value;
    }
    bool has_condition = false, has_transition = false;
    XmlEvent c;
    while (child(n, c)) {
      if (c.kind == XmlEvent::Kind::Text) {
        stray_text(c, n.name);
      } else if (same(c.name, "action")) {
        if (!call(element_of(c), t.actions.emplace_back())) t.actions.pop_back();
      } else if (same(c.name, "transition")) {
        if (has_transition) {
          report(at(c), "a second <transition> in one " + tag(n.name) + "; a trigger leads to one state");
          continue;
        }
        has_transition = true;
        Element tr = element_of(c);
        auto [next, note] = allow_attributes(tr, {"next_state", "note"});
        if (!next) {
          report(at(tr), "<transition> needs a next_state attribute");
        } else {
          t.next_state = next->value;
          t.next_state_where = value_at(*next);
        }
        if (note) t.note = note->value;
        no_children(tr);
      } else if (!event && same(c.name, "condition")) {
        if (has_condition) {
          report(at(c), "a second <condition> in one <on_condition>; write one condition per on_condition");
          continue;
        }
        has_condition = true;
        if (!call(element_of(c), t.condition)) t.condition.handler = "Unreadable";  // reported already; keeps the checker quiet
      } else {
        unknown(c, n.name, event ? "action or transition" : "condition, action or transition");
      }
    }
    if (!event && !has_condition)
      report(at(n), "<on_condition> of state " + quoted(state) + " needs a <condition> (a handler call returning BOOLEAN)");
  }

  void state(const Element& n, State& st) {
    st.where = at(n);
    auto [name, type, note] = allow_attributes(n, {"name", "type", "note"});
    required(n, name, "name", st.name);
    if (note) st.note = note->value;
    if (type) {
      if (auto k = parse_kind(type->value)) st.kind = *k;
      else
        report(value_at(*type), "unknown state type " + quoted(type->value) + " of state " + quoted(st.name) +
                                    " (expected INITIAL_STATE, NORMAL_STATE or FINAL_STATE)");
    }
    XmlEvent c;
    while (child(n, c)) {
      if (c.kind == XmlEvent::Kind::Text) stray_text(c, "state");
      else if (same(c.name, "on_entry")) calls(element_of(c), st.on_entry);
      else if (same(c.name, "on_do")) calls(element_of(c), st.on_do);
      else if (same(c.name, "on_exit")) calls(element_of(c), st.on_exit);
      else if (same(c.name, "on_event") || same(c.name, "on_condition")) trigger(element_of(c), st.name, st.triggers.emplace_back());
      else unknown(c, "state", "on_entry, on_do, on_exit, on_event or on_condition");
    }
  }

  void sequence(const Element& n, Sequence& seq) {
    seq.where = at(n);
    auto [name] = allow_attributes(n, {"name"});
    required(n, name, "name", seq.name);
    // A plan's sequence may hold 100,000 states: the vector is sized once instead of moving them
    // all each time it grows, and each state is read in its place (and moved out again if it is
    // AllStates).
    seq.states.reserve(events_.count_children("state"));
    advise_huge_pages(seq.states);
    XmlEvent c;
    while (child(n, c)) {
      if (c.kind == XmlEvent::Kind::Text) {
        stray_text(c, "sequence");
        continue;
      }
      if (!same(c.name, "state")) {
        unknown(c, "sequence", "state");
        continue;
      }
      State& st = seq.states.emplace_back();
      state(element_of(c), st);
      if (st.name != kAllStates) continue;
      if (seq.all_states)
        report(st.where, "a second AllStates in sequence " + quoted(seq.name) + " (the first is at line " +
                             std::to_string(seq.all_states->where.line) + ")");
      else
        seq.all_states = std::move(st);
      seq.states.pop_back();
    }
  }

  Agent agent(const Element& n) {
    Agent a;
    a.where = at(n);
    auto [name, start_sequence, p] = allow_attributes(n, {"name", "start_sequence", "start_priority"});
    required(n, name, "name", a.name);
    required(n, start_sequence, "start_sequence", a.start_sequence, &a.name, "of agent");
    if (p) {
      auto v = parse_integer(p->value);
      if (!v || *v < -1000000 || *v > 1000000)
        report(value_at(*p), "start_priority " + quoted(p->value) + " of agent " + quoted(a.name) + " is not an integer");
      else
        a.start_priority = static_cast<int>(*v);
    }
    no_children(n);  // after the attributes, which last only until the next event
    return a;
  }

  Events& events_;
  std::string_view source_;
  const LineIndex& lines_;
  std::vector<Diagnostic> problems_;
  std::size_t set_at_ = 0;  // where <IsenPropertiesSet> starts
};

std::string syntax_message(const pugi::xml_parse_result& r) {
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

// From this size on (some 20,000 states) the model is built on huge pages.
constexpr std::size_t kLargeText = std::size_t{4} << 20;

}  // namespace

Scenario read_isen_xml_tokens(std::string_view text, const std::string& filename) {
  LineIndex lines(text, FileName(filename));
  XmlTokens tokens(text);
  return IsenReader<XmlTokens>(tokens, text, lines, {}).read();
}

Scenario read_isen_xml_dom(std::string_view text, const std::string& filename) {
  LineIndex lines(text, FileName(filename));
  // Parsed in place so that every name and value points into the buffer at its source offset. An
  // element's first text is kept in the element instead of a child node (parse_embed_pcdata).
  std::string buffer(text);
  pugi::xml_document doc;
  pugi::xml_parse_result parsed = doc.load_buffer_inplace(buffer.data(), buffer.size(),
                                                          pugi::parse_default | pugi::parse_embed_pcdata,
                                                          pugi::encoding_utf8);
  if (!parsed) {
    auto off = static_cast<std::size_t>(parsed.offset);
    std::string message = syntax_message(parsed);
    if (parsed.status == pugi::status_end_element_mismatch) {
      std::size_t end = off;
      while (end < text.size() && text[end] != '>' && text[end] != ' ' && text[end] != '\n') ++end;
      message = "XML: closing tag </" + std::string(text.substr(off, end - off)) +
                "> does not match the element it closes";
    }
    throw InputError(Diagnostic{lines.at(off), message});
  }
  auto offset = [&](const char* p) { return static_cast<std::size_t>(p - buffer.data()); };
  std::vector<Diagnostic> problems;
  pugi::xml_node root;
  for (pugi::xml_node n : doc.children()) {
    if (n.type() == pugi::node_element) {
      if (root)
        problems.push_back({lines.at(offset(n.name()) - 1),
                            "a second root element <" + std::string(n.name()) + ">; a file holds one <Model_Xml>"});
      else
        root = n;
    } else if (n.type() == pugi::node_pcdata || n.type() == pugi::node_cdata) {
      problems.push_back({lines.at(offset(n.value())), "text outside the root element"});
    }
  }
  if (!root) {
    problems.push_back({lines.at(0), "no root element: expected <Model_Xml>"});
    sort_diagnostics(problems);
    throw InputError(std::move(problems));
  }
  DomEvents events(root, buffer.data());
  return IsenReader<DomEvents>(events, text, lines, std::move(problems)).read();
}

Scenario read_isen_xml(std::string_view text, const std::string& filename) {
  // The model takes some 3.5 bytes per byte of XML, in small blocks (a state is four).
  HugePageHeap heap(text.size() >= kLargeText ? 4 * text.size() : 0);
  try {
    return read_isen_xml_tokens(text, filename);
  } catch (const NeedsDom&) {
    return read_isen_xml_dom(text, filename);
  }
}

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
