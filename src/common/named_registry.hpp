#pragma once
// The table behind an extension point (the planner's heuristics, the scenario formats): one row
// per entry, each with its name, its one-line help and whatever builds it, declared together in
// one place. The command line takes its choices, its refusal of an unknown name and its --help
// text from the table (cli/registry_choice.hpp), so adding an entry is one row.
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace midas {

// Entry: a struct with `std::string name` and `std::string help` (one line: what it is or does).
template <typename Entry>
class NamedRegistry {
 public:
  // `what` names an entry in messages ("heuristic"); the first row is the default.
  NamedRegistry(std::string what, std::vector<Entry> entries) : what_(std::move(what)), entries_(std::move(entries)) {
    if (entries_.empty()) throw std::logic_error("a registry of " + what_ + "s without entries");
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i].name.empty() || entries_[i].help.empty())
        throw std::logic_error("a " + what_ + " registered without a name or help");
      for (std::size_t j = 0; j < i; ++j)
        if (entries_[j].name == entries_[i].name)
          throw std::logic_error(what_ + " '" + entries_[i].name + "' registered twice");
    }
  }

  const std::string& what() const { return what_; }
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry& default_entry() const { return entries_.front(); }

  // The row named `name`, or nullptr.
  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  // The row named `name`; throws std::invalid_argument with unknown(name) when there is none.
  const Entry& at(std::string_view name) const {
    if (const Entry* e = find(name)) return *e;
    throw std::invalid_argument(unknown(name));
  }

  std::vector<std::string> names() const {
    std::vector<std::string> v;
    for (const Entry& e : entries_) v.push_back(e.name);
    return v;
  }
  // "lmcut, hmax, blind"
  std::string name_list() const {
    std::string text;
    for (const Entry& e : entries_) text += (text.empty() ? "" : ", ") + e.name;
    return text;
  }
  // "unknown heuristic 'ff'; known: lmcut, hmax, blind"
  std::string unknown(std::string_view name) const {
    return "unknown " + what_ + " '" + std::string(name) + "'; known: " + name_list();
  }
  // "lmcut (default): ...; hmax: ...; blind: ...", with `default_name` marked (none when empty).
  std::string help(std::string_view default_name) const {
    std::string text;
    for (const Entry& e : entries_) {
      if (!text.empty()) text += "; ";
      text += e.name + (e.name == default_name ? " (default): " : ": ") + e.help;
    }
    return text;
  }

 private:
  std::string what_;
  std::vector<Entry> entries_;
};

}  // namespace midas
