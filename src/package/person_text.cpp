#include "package/person_text.hpp"

#include <cctype>

#include "package/robot_package.hpp"
#include "package/request_text.hpp"

namespace midas::package {
namespace {

using text::lower;

bool name_char(char c) {
  unsigned char u = static_cast<unsigned char>(c);
  return std::isalnum(u) || c == '-' || c == '_';
}

bool ends_with(std::string_view s, std::string_view end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// The words bring their own determiner ("the kitchen table", "your armchair", "my dock").
bool has_determiner(std::string_view words) {
  for (std::string_view d : {"the ", "your ", "my ", "a ", "an ", "his ", "her ", "our ", "their "})
    if (words.substr(0, d.size()) == d) return true;
  return false;
}

// "your house keys" is plural; "the box", "the bus" are not.
bool plural(std::string_view words) {
  std::size_t space = words.rfind(' ');
  std::string_view last = space == std::string_view::npos ? words : words.substr(space + 1);
  return last.size() > 3 && last.back() == 's' && !ends_with(last, "ss") && !ends_with(last, "us");
}

}  // namespace

PersonText::PersonText(const RobotPackage& package, const pddl::Problem& home) {
  auto add = [&](const std::string& name, const std::string& label) {
    std::string key = lower(name);
    if (key.empty() || words_.count(key)) return;
    std::string said = package.words.object(name, label);
    if (lower(said) != key) words_[key] = said;
  };
  for (const world::Item& i : package.world.items) add(i.name, i.label);
  for (const pddl::TypedName& c : package.domain.constants) add(c.name, "");
  for (const pddl::TypedName& o : home.objects) add(o.name, "");
  for (const world::Room& r : package.world.rooms) add(r.name, "");
  for (const world::Door& d : package.world.doors) add(d.name, "");
  for (const world::Waypoint& w : package.world.waypoints) add(w.name, "");
  for (const world::Scene& s : package.world.scenes) add(s.name, "");
}

std::string PersonText::say(std::string_view text) const {
  std::string out;
  bool was_plural = false;  // the last name said was plural: an "is" right after agrees
  std::size_t i = 0;
  while (i < text.size()) {
    if (!name_char(text[i])) {
      out += text[i++];
      continue;
    }
    std::size_t start = i;
    while (i < text.size() && name_char(text[i])) ++i;
    // A trailing '-' or '_' is punctuation, not part of a name.
    while (i > start + 1 && (text[i - 1] == '-' || text[i - 1] == '_')) --i;
    const std::string_view token = text.substr(start, i - start);
    const std::string key = lower(token);
    if (key == "is" && was_plural && ends_with(out, " ")) {
      out += token[0] == 'I' ? "Are" : "are";
      was_plural = false;
      continue;
    }
    auto it = words_.find(key);
    if (it == words_.end()) {
      out += token;
      was_plural = false;
      continue;
    }
    std::string words = it->second;
    const std::string before = lower(out);
    // Said already: "the kitchen table" names the table in its words.
    if (ends_with(before + key, lower(words))) {
      out += token;
      was_plural = plural(words);
      continue;
    }
    // "the " + "your armchair": the words' own determiner stands.
    if (has_determiner(lower(words)) && (ends_with(before, " the ") || before == "the ")) {
      bool capital = out[out.size() - 4] == 'T';
      out.erase(out.size() - 4);
      if (capital && !words.empty()) words[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(words[0])));
    } else if (!words.empty() && std::isupper(static_cast<unsigned char>(token[0]))) {
      words[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(words[0])));
    }
    out += words;
    was_plural = plural(words);
  }
  return out;
}

}  // namespace midas::package
