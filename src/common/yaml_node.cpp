#include "common/yaml_node.hpp"

#include <yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>

#include "common/diagnostic.hpp"

namespace midas::yaml {

Node Node::sequence() {
  Node n;
  n.kind_ = Kind::Sequence;
  return n;
}

const Node& Node::none() {
  static const Node undefined;
  return undefined;
}

const Node& Node::operator[](std::string_view key) const {
  for (const auto& [k, v] : entries_)
    if (k.kind_ == Kind::Scalar && k.text_ == key) return v;
  return none();
}

std::optional<double> Node::number() const {
  if (kind_ != Kind::Scalar || text_.empty()) return std::nullopt;
  std::string_view t = text_;
  bool minus = t.front() == '-';
  if (t.front() == '+' || minus) t.remove_prefix(1);
  if (t == ".inf" || t == ".Inf" || t == ".INF") return minus ? -HUGE_VAL : HUGE_VAL;
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return text_.size() == t.size() ? std::optional<double>(NAN) : std::nullopt;
  // from_chars also reads "inf", "nan" and hexadecimal digits after a sign: not YAML's numbers.
  if (t.empty() || !(std::isdigit(static_cast<unsigned char>(t.front())) || t.front() == '.')) return std::nullopt;
  double v = 0;
  auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return minus ? -v : v;
}

const Node& Node::operator[](std::size_t index) const { return index < items_.size() ? items_[index] : none(); }

namespace {

// The line and column (1-based) of a byte offset: libyaml's reader errors give only the offset.
SourceLocation location_of(std::string_view text, std::size_t offset, const std::string& file) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return SourceLocation{file, line, column};
}

SourceLocation location_of(const yaml_mark_t& m, const std::string& file) {
  return SourceLocation{file, static_cast<int>(m.line) + 1, static_cast<int>(m.column) + 1};
}

std::size_t count_nodes(const Node& n) {
  std::size_t count = 1;
  for (const Node& item : n.items()) count += count_nodes(item);
  for (const auto& [k, v] : n.entries()) count += count_nodes(k) + count_nodes(v);
  return count;
}

}  // namespace

// Builds the tree from libyaml's events without recursion (so that nesting costs heap, not
// stack): a stack of the lists and mappings still open, each finished node going into the
// innermost one.
class TreeBuilder {
 public:
  TreeBuilder(std::string_view text, const std::string& file, int max_depth)
      : text_(text), file_(file), max_depth_(max_depth), budget_(10 * text.size() + 10000) {}

  Node run() {
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) throw InputError(Diagnostic{{file_, 0, 0}, "YAML: out of memory"});
    std::unique_ptr<yaml_parser_t, void (*)(yaml_parser_t*)> owner(&parser, yaml_parser_delete);
    yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text_.data()), text_.size());
    root_.kind_ = Node::Kind::Null;  // a text without a document
    root_.mark_ = Mark{0, 0};
    for (bool more = true; more;) {
      yaml_event_t event;
      if (!yaml_parser_parse(&parser, &event)) syntax_error(parser);
      std::unique_ptr<yaml_event_t, void (*)(yaml_event_t*)> held(&event, yaml_event_delete);
      more = take(event);
    }
    return std::move(root_);
  }

 private:
  // A list or mapping not yet ended; a mapping alternates keys and values.
  struct Open {
    Node node;
    std::string anchor;
    bool flow = false;
    bool has_key = false;
    Node key;
  };

  // Takes one event; false once the first document has ended.
  bool take(const yaml_event_t& e) {
    Mark at{static_cast<int>(e.start_mark.line), static_cast<int>(e.start_mark.column)};
    switch (e.type) {
      case YAML_SCALAR_EVENT: {
        const auto& s = e.data.scalar;
        Node n;
        n.mark_ = at;
        n.text_.assign(reinterpret_cast<const char*>(s.value), s.length);
        bool plain = s.style == YAML_PLAIN_SCALAR_STYLE || s.style == YAML_ANY_SCALAR_STYLE;
        n.quoted_ = s.style == YAML_SINGLE_QUOTED_SCALAR_STYLE || s.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
        bool null_word = n.text_.empty() || n.text_ == "~" || n.text_ == "null" || n.text_ == "Null" || n.text_ == "NULL";
        n.kind_ = plain && !s.tag && null_word ? Node::Kind::Null : Node::Kind::Scalar;
        if (n.kind_ == Node::Kind::Null) n.text_.clear();
        finish(std::move(n), s.anchor, e.start_mark);
        return true;
      }
      case YAML_SEQUENCE_START_EVENT:
        start(Node::Kind::Sequence, at, e.data.sequence_start.anchor,
              e.data.sequence_start.style == YAML_FLOW_SEQUENCE_STYLE, e.start_mark);
        return true;
      case YAML_MAPPING_START_EVENT:
        start(Node::Kind::Map, at, e.data.mapping_start.anchor, e.data.mapping_start.style == YAML_FLOW_MAPPING_STYLE,
              e.start_mark);
        return true;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT: {
        Open o = std::move(open_.back());
        open_.pop_back();
        finish(std::move(o.node), o.anchor.empty() ? nullptr : reinterpret_cast<const yaml_char_t*>(o.anchor.c_str()),
               e.start_mark);
        return true;
      }
      case YAML_ALIAS_EVENT: {
        std::string name(reinterpret_cast<const char*>(e.data.alias.anchor));
        auto it = anchors_.find(name);
        if (it == anchors_.end())  // libyaml leaves this to the application
          throw InputError(Diagnostic{location_of(e.start_mark, file_), "YAML: alias '*" + name + "' names no anchor before it"});
        spend(it->second.second, e.start_mark);
        Node copy = it->second.first;
        place(std::move(copy));
        return true;
      }
      case YAML_DOCUMENT_END_EVENT:
        return false;  // the first document only, as a reader of one file expects
      case YAML_STREAM_END_EVENT:
        return false;
      default:  // stream and document starts
        return true;
    }
  }

  void start(Node::Kind kind, Mark at, const yaml_char_t* anchor, bool flow, const yaml_mark_t& where) {
    if (static_cast<int>(open_.size()) >= max_depth_)
      throw InputError(Diagnostic{location_of(where, file_), std::string(flow ? "brackets" : "lists and mappings") +
                                                                 " nested more than " + std::to_string(max_depth_) +
                                                                 " deep"});
    Open o;
    o.node.kind_ = kind;
    o.node.mark_ = at;
    if (anchor) o.anchor = reinterpret_cast<const char*>(anchor);
    o.flow = flow;
    open_.push_back(std::move(o));
  }

  // A node complete: kept under its anchor if it has one, then placed.
  void finish(Node n, const yaml_char_t* anchor, const yaml_mark_t& where) {
    spend(1, where);
    if (anchor) anchors_[reinterpret_cast<const char*>(anchor)] = {n, count_nodes(n)};
    place(std::move(n));
  }

  void place(Node n) {
    if (open_.empty()) {
      root_ = std::move(n);
      return;
    }
    Open& o = open_.back();
    if (o.node.kind_ == Node::Kind::Sequence) {
      o.node.items_.push_back(std::move(n));
    } else if (!o.has_key) {
      o.key = std::move(n);
      o.has_key = true;
    } else {
      o.node.entries_.emplace_back(std::move(o.key), std::move(n));
      o.has_key = false;
    }
  }

  // Aliases copy what they name: a few lines of anchors and aliases must not grow into millions
  // of nodes (the "billion laughs").
  void spend(std::size_t nodes, const yaml_mark_t& where) {
    nodes_ += nodes;
    if (nodes_ > budget_)
      throw InputError(Diagnostic{location_of(where, file_), "YAML: aliases expand to more than " +
                                                                 std::to_string(budget_) + " nodes"});
  }

  [[noreturn]] void syntax_error(const yaml_parser_t& p) {
    std::string problem = p.problem ? p.problem : "malformed YAML";
    if (p.error == YAML_READER_ERROR)  // bad bytes: libyaml gives the offset only
      throw InputError(Diagnostic{location_of(text_, p.problem_offset, file_), "YAML: " + problem});
    if (p.context) {
      SourceLocation c = where(p.context_mark);
      problem += " " + std::string(p.context) + " begun at line " + std::to_string(c.line) + ", column " +
                 std::to_string(c.column);
    }
    throw InputError(Diagnostic{where(p.problem_mark), "YAML: " + problem});
  }

  // libyaml puts the end of a text without a final newline on a line after it: said at the end.
  SourceLocation where(const yaml_mark_t& m) const {
    return m.index >= text_.size() ? location_of(text_, text_.size(), file_) : location_of(m, file_);
  }

  std::string_view text_;
  const std::string& file_;
  int max_depth_;
  std::size_t budget_;
  std::size_t nodes_ = 0;
  std::vector<Open> open_;
  std::map<std::string, std::pair<Node, std::size_t>> anchors_;  // the node and its size in nodes
  Node root_;
};

Node parse(std::string_view text, const std::string& file, int max_depth) {
  return TreeBuilder(text, file, max_depth).run();
}

}  // namespace midas::yaml
