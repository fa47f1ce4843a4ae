#pragma once
// A YAML document as a tree of read-only nodes, parsed by libyaml: what the package's readers
// (common/yaml_reader.hpp) walk. Each node keeps where it starts in the text, so that every
// problem found later is reported at its line and column.
//
//   yaml::Node root = yaml::parse("speed: 0.2\n", "robot.yaml", 64);
//   root["speed"].scalar();          // "0.2"
//   root["radius"].defined();        // false: a key that is not there
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace midas::yaml {

// 0-based, as libyaml counts; -1 for a node that is not from the text (a missing key's).
struct Mark {
  int line = -1;
  int column = -1;
};

class Node {
 public:
  enum class Kind { Undefined, Null, Scalar, Sequence, Map };

  Node() = default;  // undefined: what looking up a missing key or index gives
  static Node sequence();  // an empty list, for a default

  Kind kind() const { return kind_; }
  bool defined() const { return kind_ != Kind::Undefined; }
  explicit operator bool() const { return defined(); }
  // A plain `~`, `null`, `Null`, `NULL` or nothing at all (`key:`) is null, not a scalar.
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  bool is_map() const { return kind_ == Kind::Map; }

  // A scalar's text (escapes resolved, quotes removed); empty for any other node.
  const std::string& scalar() const { return text_; }
  // Whether the scalar was written in quotes ('...' or "..."): its text starts a column on.
  bool quoted() const { return quoted_; }
  // A scalar that reads as a YAML number (an optional sign, digits with a point or an exponent,
  // .inf, .nan), all of it; nullopt for anything else.
  std::optional<double> number() const;
  Mark mark() const { return mark_; }

  // The entries of a list or mapping; 0 for anything else.
  std::size_t size() const { return kind_ == Kind::Map ? entries_.size() : items_.size(); }
  // A mapping's value for the first key that is the scalar `key`; undefined when there is none
  // or this is no mapping.
  const Node& operator[](std::string_view key) const;
  // A list's entry; undefined when out of range or this is no list.
  const Node& operator[](std::size_t index) const;
  const Node& operator[](int index) const { return index < 0 ? none() : (*this)[static_cast<std::size_t>(index)]; }

  // A list's entries; empty for anything else.
  const std::vector<Node>& items() const { return items_; }
  // A mapping's keys and values in file order, a key given twice included; empty for anything else.
  const std::vector<std::pair<Node, Node>>& entries() const { return entries_; }

 private:
  friend class TreeBuilder;
  static const Node& none();

  Kind kind_ = Kind::Undefined;
  bool quoted_ = false;
  Mark mark_;
  std::string text_;
  std::vector<Node> items_;
  std::vector<std::pair<Node, Node>> entries_;
};

// The first document of `text` (a text with none is a null node). Throws InputError at the
// problem's file:line:col for a YAML syntax error, for lists and mappings nested more than
// `max_depth` deep, or for aliases that would expand to an absurd number of nodes.
Node parse(std::string_view text, const std::string& file, int max_depth);

}  // namespace midas::yaml
