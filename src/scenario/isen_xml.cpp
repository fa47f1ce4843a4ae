#include "scenario/isen_xml.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <optional>
#include <sys/mman.h>

#include <pugixml.hpp>

#include "common/xml_escape.hpp"
#include "scenario/check.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/source_text.hpp"
#include "scenario/values.hpp"
#include "scenario/xml_out.hpp"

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

// Element and attribute names are tested against several in turn: lengths first, which tells
// most apart (on_entry, on_do, on_exit, on_event, on_condition) without looking at a letter.
bool same(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()) == 0;
}

// One child of an element as the reader sees it: an element, or a text (PCDATA or CDATA).
struct Child {
  pugi::xml_node node;  // the element, or the text's node (null for the text embedded in its parent)
  bool text = false;
  bool cdata = false;
  std::string_view value;  // a text's decoded value
};

// Builds the Scenario from pugixml's DOM, parsed in place (so that every name and value lies at
// its source offset in the buffer) with parse_embed_pcdata, reporting every problem at its place.
class IsenReader {
 public:
  IsenReader(const char* buffer, std::string_view source, const LineIndex& lines, std::vector<Diagnostic> problems)
      : buffer_(buffer), source_(source), lines_(lines), problems_(std::move(problems)) {}

  Scenario read(pugi::xml_node root) {
    Scenario scenario;
    try {
      this->root(root, scenario);
    } catch (const Stop&) {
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

  std::size_t offset(const char* p) const { return static_cast<std::size_t>(p - buffer_); }

  // Calls f(const Child&) for each element and text the element holds, in document order: the
  // text pugixml embedded in the element itself first (parse_embed_pcdata keeps an element's
  // leading text there instead of in a node), then its child nodes; comments and the like are
  // not kept by parse_default.
  template <class F>
  void children(pugi::xml_node n, F&& f) {
    if (*n.value() != '\0') f(Child{pugi::xml_node(), true, false, n.value()});
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      pugi::xml_node_type type = c.type();
      if (type == pugi::node_element) f(Child{c, false, false, {}});
      else if (type == pugi::node_pcdata || type == pugi::node_cdata)
        f(Child{c, true, type == pugi::node_cdata, c.value()});
    }
  }

  [[noreturn]] void fail(const SourceLocation& where, std::string message) {
    report(where, std::move(message));
    throw Stop{};
  }
  void report(const SourceLocation& where, std::string message) { problems_.push_back({where, std::move(message)}); }

  SourceLocation at(pugi::xml_node n) const { return lines_.at(offset(n.name()) - 1); }  // its '<'
  SourceLocation at(pugi::xml_attribute a) const { return lines_.at(offset(a.name())); }
  SourceLocation value_at(pugi::xml_attribute a) const { return lines_.at(offset(a.value())); }
  SourceLocation at(const Child& c) const { return c.node ? at(c.node) : lines_.at(0); }
  std::size_t text_offset(const Child& c) const { return offset(c.value.data()); }

  // Text where only elements belong.
  void stray_text(const Child& c, std::string_view parent) {
    std::string_view text = c.value;
    std::size_t first = text.find_first_not_of(" \t\r\n");
    std::size_t last = text.find_last_not_of(" \t\r\n");
    text = first == std::string_view::npos ? std::string_view{} : text.substr(first, last - first + 1);
    std::string shown = text.size() > 30 ? std::string(text.substr(0, 27)) + "..." : std::string(text);
    report(lines_.at(text_offset(c) + (first == std::string_view::npos ? 0 : first)),
           "unexpected text " + quoted(shown) + " in " + tag(parent));
  }

  void unknown(pugi::xml_node n, std::string_view parent, const char* expected) {
    report(at(n), "unknown element <" + std::string(n.name()) + "> in " + tag(parent) + " (expected " + expected + ")");
  }

  void no_children(pugi::xml_node n) {
    children(n, [&](const Child& c) {
      if (c.text) stray_text(c, n.name());
      else report(at(c.node), tag(n.name()) + " holds no elements, found " + tag(c.node.name()));
    });
  }

  // Reports every attribute of `n` not in `names`, and returns those found in the order of
  // `names` (null when absent): one walk over the attributes instead of one look-up per name.
  // The first of repeated attributes counts, as with pugixml's attribute().
  template <std::size_t N>
  std::array<pugi::xml_attribute, N> allow_attributes(pugi::xml_node n, const std::string_view (&names)[N]) {
    std::array<pugi::xml_attribute, N> found{};
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
      std::string_view name = a.name();
      std::size_t k = 0;
      while (k < N && !same(name, names[k])) ++k;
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
  void unknown_attribute(pugi::xml_node n, pugi::xml_attribute a, const std::string_view* names, std::size_t count) {
    std::string_view name = a.name();
    if (name == "xmlns" || name.substr(0, 6) == "xmlns:") return;
    std::string list;
    for (std::size_t k = 0; k < count; ++k) list.append(list.empty() ? "" : ", ").append(names[k]);
    report(at(a), "unknown attribute " + std::string(name) + " on " + tag(n.name()) +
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

  void root(pugi::xml_node root, Scenario& scenario) {
    if (!same(root.name(), "Model_Xml"))
      fail(at(root), "the root element is <" + std::string(root.name()) + ">, expected <Model_Xml>");
    no_attributes(root);
    bool has_set = false;
    children(root, [&](const Child& c) {
      if (c.text) {
        stray_text(c, "Model_Xml");
      } else if (same(c.node.name(), "IsenPropertiesSet")) {
        if (has_set) {
          report(at(c.node), "a second <IsenPropertiesSet>; <Model_Xml> holds one");
        } else {
          has_set = true;
          set_at_ = offset(c.node.name()) - 1;
          properties(c.node, scenario);
        }
      } else {
        unknown(c.node, "Model_Xml", "IsenPropertiesSet");
      }
    });
    if (!has_set) fail(at(root), "<Model_Xml> has no <IsenPropertiesSet>");
  }

  void properties(pugi::xml_node set, Scenario& scenario) {
    auto [name] = allow_attributes(set, {"name"});
    if (name) scenario.name = name.value();
    children(set, [&](const Child& c) {
      if (c.text) return stray_text(c, "IsenPropertiesSet");
      std::string_view n = c.node.name();
      if (same(n, "constant") || same(n, "variable")) scenario.variables.push_back(variable(c.node));
      else if (same(n, "sequence")) sequence(c.node, scenario.sequences.emplace_back());
      else if (same(n, "agent")) scenario.agents.push_back(agent(c.node));
      else unknown(c.node, "IsenPropertiesSet", "constant, variable, sequence or agent");
    });
  }

  Variable variable(pugi::xml_node n) {
    Variable v;
    v.constant = same(n.name(), "constant");
    v.where = at(n);
    variable_attributes(n, v);
    no_children(n);
    return v;
  }
  void variable_attributes(pugi::xml_node n, Variable& v) {
    const char* what = v.constant ? "constant" : "variable";
    auto [name, type, contents] = allow_attributes(n, {"name", "type", "contents"});
    required(n, name, "name", v.name);
    std::string label = std::string(what) + " " + quoted(v.name);
    if (!type) {
      report(at(n), label + " needs a type attribute (integer, boolean, string or vector)");
      v.initial = default_value(v.type);
      return;
    }
    auto t = parse_type_name(type.value());
    if (!t) {
      report(value_at(type), "unknown type " + quoted(type.value()) + " of " + label +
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
    auto value = parse_contents(contents.value(), v.type, why);
    if (!value) {
      report(value_at(contents), "the contents of " + label + " do not fit its type " +
                                     std::string(type_name(v.type)) + ": " + why);
      return;
    }
    v.initial = std::move(*value);
  }

  // Reads the handler call held as text by <action> or <condition> into `out`, which is left as it
  // was when there is none (reported).
  bool call(pugi::xml_node n, HandlerCall& out) {
    no_attributes(n);
    // One text, PCDATA or CDATA; more text after it (split by a CDATA section, a comment or an
    // element) is refused.
    int pieces = 0;
    bool entities = true;  // PCDATA: its entities were decoded
    std::size_t text_at = 0;
    std::string_view value;
    bool element = false;
    children(n, [&](const Child& c) {
      if (element) return;
      if (c.text) {
        if (pieces++ == 0) {
          value = c.value;
          text_at = text_offset(c);
          entities = !c.cdata;
        }
        return;
      }
      report(at(c.node), "<" + std::string(n.name()) + "> holds a handler call as text, not an element <" +
                             std::string(c.node.name()) + ">");
      element = true;
    });
    if (element) return false;
    if (pieces == 0) {
      report(at(n), "empty <" + std::string(n.name()) + ">: expected a handler call such as Name(arg=value)");
      return false;
    }
    if (pieces > 1) {
      report(at(n), "<" + std::string(n.name()) + "> is split in pieces; write the handler call as one text");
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

  void calls(pugi::xml_node block, std::vector<HandlerCall>& out) {
    no_attributes(block);
    children(block, [&](const Child& c) {
      if (c.text) stray_text(c, block.name());
      else if (same(c.node.name(), "action")) {
        if (!call(c.node, out.emplace_back())) out.pop_back();
      } else {
        unknown(c.node, block.name(), "action");
      }
    });
  }

  void trigger(pugi::xml_node n, const std::string& state, Trigger& t) {
    t.where = at(n);
    bool event = same(n.name(), "on_event");
    t.kind = event ? Trigger::Kind::Event : Trigger::Kind::Condition;
    if (event) {
      auto [name, note] = allow_attributes(n, {"name", "note"});
      required(n, name, "name", t.event, &state, "of state");
      if (note) t.note = note.value();
    } else {
      auto [note] = allow_attributes(n, {"note"});
      if (note) t.note = note.value();
    }
    bool has_condition = false, has_transition = false;
    children(n, [&](const Child& c) {
      if (c.text) return stray_text(c, n.name());
      std::string_view name = c.node.name();
      if (same(name, "action")) {
        if (!call(c.node, t.actions.emplace_back())) t.actions.pop_back();
      } else if (same(name, "transition")) {
        if (has_transition) {
          report(at(c.node), "a second <transition> in one " + tag(n.name()) + "; a trigger leads to one state");
          return;
        }
        has_transition = true;
        auto [next, note] = allow_attributes(c.node, {"next_state", "note"});
        if (!next) {
          report(at(c.node), "<transition> needs a next_state attribute");
        } else {
          t.next_state = next.value();
          t.next_state_where = value_at(next);
        }
        if (note) t.note = note.value();
        no_children(c.node);
      } else if (!event && same(name, "condition")) {
        if (has_condition) {
          report(at(c.node), "a second <condition> in one <on_condition>; write one condition per on_condition");
          return;
        }
        has_condition = true;
        if (!call(c.node, t.condition)) t.condition.handler = "Unreadable";  // reported already; keeps the checker quiet
      } else {
        unknown(c.node, n.name(), event ? "action or transition" : "condition, action or transition");
      }
    });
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
    children(n, [&](const Child& c) {
      if (c.text) return stray_text(c, "state");
      std::string_view b = c.node.name();
      if (same(b, "on_entry")) calls(c.node, st.on_entry);
      else if (same(b, "on_do")) calls(c.node, st.on_do);
      else if (same(b, "on_exit")) calls(c.node, st.on_exit);
      else if (same(b, "on_event") || same(b, "on_condition")) trigger(c.node, st.name, st.triggers.emplace_back());
      else unknown(c.node, "state", "on_entry, on_do, on_exit, on_event or on_condition");
    });
  }

  void sequence(pugi::xml_node n, Sequence& seq) {
    seq.where = at(n);
    auto [name] = allow_attributes(n, {"name"});
    required(n, name, "name", seq.name);
    // A plan's sequence may hold 100,000 states: the vector is sized once instead of moving them
    // all each time it grows, and each state is read in its place (and moved out again if it is
    // AllStates).
    std::size_t count = 0;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) count += c.type() == pugi::node_element;
    seq.states.reserve(count);
    children(n, [&](const Child& c) {
      if (c.text) return stray_text(c, "sequence");
      if (!same(c.node.name(), "state")) return unknown(c.node, "sequence", "state");
      State& st = seq.states.emplace_back();
      state(c.node, st);
      if (st.name != kAllStates) return;
      if (seq.all_states)
        report(st.where, "a second AllStates in sequence " + quoted(seq.name) + " (the first is at line " +
                             std::to_string(seq.all_states->where.line) + ")");
      else
        seq.all_states = std::move(st);
      seq.states.pop_back();
    });
  }

  Agent agent(pugi::xml_node n) {
    Agent a;
    a.where = at(n);
    auto [name, start_sequence, p] = allow_attributes(n, {"name", "start_sequence", "start_priority"});
    required(n, name, "name", a.name);
    required(n, start_sequence, "start_sequence", a.start_sequence, &a.name, "of agent");
    if (p) {
      auto v = parse_integer(p.value());
      if (!v || *v < -1000000 || *v > 1000000)
        report(value_at(p), "start_priority " + quoted(p.value()) + " of agent " + quoted(a.name) + " is not an integer");
      else
        a.start_priority = static_cast<int>(*v);
    }
    no_children(n);
    return a;
  }

  const char* buffer_;
  std::string_view source_;
  const LineIndex& lines_;
  std::vector<Diagnostic> problems_;
  std::size_t set_at_ = 0;  // where <IsenPropertiesSet> starts
};

// One buffer per scenario for what reading it takes from pugixml: the copy of the text it parses
// in place and its DOM, mapped at once, asked for huge pages (a 100,000-state file is some 20 MB
// of text and 40 MB of DOM: 15,000 page faults of 4 KB otherwise), handed out in order and
// unmapped whole with the scenario's document. Only this reading's pugixml allocations go there:
// the rest of the process, pugixml's other uses included, keeps glibc's heap as it is.
class XmlArena {
 public:
  explicit XmlArena(std::size_t bytes) {
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    size_ = (bytes + kHuge - 1) & ~(kHuge - 1);
    void* p = ::mmap(nullptr, size_ + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (p == MAP_FAILED) {
      size_ = 0;
      return;
    }
    map_ = static_cast<char*>(p);
    begin_ = map_ + ((kHuge - reinterpret_cast<std::uintptr_t>(map_) % kHuge) % kHuge);  // 2 MB aligned
#ifdef MADV_HUGEPAGE
    // Advice, ignored where unsupported; only for a large text: a first touch of a huge page
    // clears 2 MB, more than a small scenario's whole reading.
    if (size_ >= 4 * kHuge) ::madvise(begin_, size_, MADV_HUGEPAGE);
#endif
  }
  ~XmlArena() {
    if (map_) ::munmap(map_, size_ + (std::size_t{2} << 20));
  }
  XmlArena(const XmlArena&) = delete;
  XmlArena& operator=(const XmlArena&) = delete;

  // 16-byte aligned, or nullptr when full (the caller then falls back to malloc).
  void* allocate(std::size_t bytes) {
    bytes = (bytes + 15) & ~std::size_t{15};
    if (!begin_ || size_ - used_ < bytes) return nullptr;
    void* p = begin_ + used_;
    used_ += bytes;
    return p;
  }
  bool owns(const void* p) const {
    auto* c = static_cast<const char*>(p);
    return begin_ && c >= begin_ && c < begin_ + size_;
  }

 private:
  char* map_ = nullptr;
  char* begin_ = nullptr;
  std::size_t size_ = 0, used_ = 0;
};

// The arena of the reading under way on this thread, if any; pugixml allocates through these.
thread_local XmlArena* t_arena = nullptr;

void* pugi_allocate(std::size_t bytes) {
  if (t_arena)
    if (void* p = t_arena->allocate(bytes)) return p;
  return std::malloc(bytes);
}

void pugi_deallocate(void* p) {
  if (t_arena && t_arena->owns(p)) return;  // freed with the arena
  std::free(p);
}

// Makes pugixml allocate through the functions above for as long as it lives: set once per
// process (pugixml's hook is global; without an arena they are malloc and free).
class ArenaScope {
 public:
  explicit ArenaScope(XmlArena& arena) : previous_(t_arena) {
    static std::once_flag hooked;
    std::call_once(hooked, [] { pugi::set_memory_management_functions(pugi_allocate, pugi_deallocate); });
    t_arena = &arena;
  }
  ~ArenaScope() { t_arena = previous_; }
  ArenaScope(const ArenaScope&) = delete;
  ArenaScope& operator=(const ArenaScope&) = delete;

 private:
  XmlArena* previous_;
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

Scenario read_isen_xml(std::string_view text, const std::string& filename) {
  LineIndex lines(text, FileName(filename));
  // Parsed in place so that every name and value points into the buffer at its source offset. An
  // element's first text is kept in the element instead of a child node (parse_embed_pcdata).
  // The copy and the DOM live in the arena; the document is destroyed before the scope ends.
  XmlArena arena(3 * text.size() + (std::size_t{1} << 20));
  ArenaScope scope(arena);
  char* copy = static_cast<char*>(pugi_allocate(text.size() + 1));
  if (!copy) throw std::bad_alloc();
  std::unique_ptr<char, void (*)(void*)> owned(copy, pugi_deallocate);
  std::memcpy(copy, text.data(), text.size());
  pugi::xml_document doc;
  pugi::xml_parse_result parsed = doc.load_buffer_inplace(copy, text.size(), pugi::parse_default | pugi::parse_embed_pcdata,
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
  auto offset = [&](const char* p) { return static_cast<std::size_t>(p - copy); };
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
  return IsenReader(copy, text, lines, std::move(problems)).read(root);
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
