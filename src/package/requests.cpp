#include "package/requests.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "common/yaml_reader.hpp"
#include "package/request_text.hpp"

namespace midas::package {
namespace {

using text::goal_error;
using text::is_space;
using text::lower;
using text::quoted;
using text::Word;
using text::words_of;

// The {slot}s of a text, in order; nullopt at the offset of an unclosed or empty brace.
struct Braces {
  std::vector<std::pair<std::string, std::size_t>> slots;  // name, offset of '{'
  std::optional<std::size_t> broken;
};
Braces braces(std::string_view text) {
  Braces b;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '{') continue;
    std::size_t close = text.find('}', i);
    if (close == std::string_view::npos || close == i + 1) {
      b.broken = i;
      return b;
    }
    b.slots.emplace_back(std::string(text.substr(i + 1, close - i - 1)), i);
    i = close;
  }
  return b;
}

SourceLocation shifted(SourceLocation at, std::size_t by) {
  at.column += static_cast<int>(by);
  return at;
}

class RequestsReader {
 public:
  RequestsReader(std::string_view text, const std::string& file) : yaml_(text, file) {}

  Requests read() {
    Requests r;
    r.file = yaml_.file();
    const yaml::Node& root = yaml_.root();
    if (!root.is_map()) {
      yaml_.report(root, "a requests file is a YAML mapping with 'slots' and 'requests'");
      yaml_.finish();
    }
    yaml_.keys(root, {"slots", "understand", "requests"}, "the requests file");
    if (const yaml::Node& u = root["understand"]; yaml_.mapping(u, "understand")) r.language = language(u);
    if (yaml_.mapping(root["slots"], "slots"))
      for (auto it = root["slots"].entries().begin(); it != root["slots"].entries().end(); ++it) {
        std::string slot = it->first.scalar();
        if (kHomeValues.count(slot)) yaml_.report(it->first, "slot " + quoted(slot) + " is a value of the home; name the slot otherwise");
        if (auto type = yaml_.text(it->second, "the slot's type")) {
          r.slots[slot] = lower(*type);  // a PDDL type: case-insensitive
          r.slot_where[slot] = yaml_.at(it->first);
        }
      }
    const yaml::Node& list = root["requests"];
    if (!list || !list.is_sequence()) yaml_.report(list ? list : root, "'requests' is a list of {name, phrases, goal}");
    else
      for (const yaml::Node& n : list.items()) request(n, r);
    yaml_.finish();
    return r;
  }

 private:
  inline static const std::set<std::string, std::less<>> kHomeValues = {"person"};

  void request(const yaml::Node& n, Requests& r) {
    if (!n.is_map()) {
      yaml_.report(n, "a request is a mapping with name, summary, phrases and goal");
      return;
    }
    yaml_.keys(n, {"name", "summary", "confirm", "phrases", "goal", "urgent"}, "a request");
    RequestTemplate t;
    t.where = yaml_.at(n);
    t.name = yaml_.text(n["name"], "name").value_or("");
    t.summary = yaml_.text(n["summary"], "summary").value_or("");
    t.confirm = yaml_.text(n["confirm"], "confirm").value_or("");
    t.goal = yaml_.text(n["goal"], "goal").value_or("");
    t.goal_where = yaml_.at(n["goal"]);
    if (n["urgent"]) t.urgent = yaml_.boolean(n["urgent"], "urgent").value_or(false);
    if (t.name.empty()) yaml_.report(n, "a request without a name");
    for (const RequestTemplate& other : r.requests)
      if (!t.name.empty() && other.name == t.name)
        yaml_.report(n["name"], "request " + quoted(t.name) + " is given twice (the first at line " +
                                    std::to_string(other.where.line) + ")");
    if (t.goal.empty()) yaml_.report(n, "request " + quoted(t.name) + " has no goal");
    std::set<std::string> filled;
    for (const yaml::Node& p : yaml_.scalars(n["phrases"], "phrases")) {
      Phrase ph;
      ph.text = p.scalar();
      ph.where = yaml_.at(p);
      Braces b = braces(ph.text);
      if (b.broken) {
        yaml_.report(shifted(ph.where, *b.broken), "an unclosed or empty '{' in the phrase");
        continue;
      }
      std::size_t i = 0;
      for (const auto& [slot, at] : b.slots) {
        for (const Word& w : words_of(std::string_view(ph.text).substr(i, at - i))) ph.parts.push_back({false, w.text});
        if (!r.slots.count(slot)) yaml_.report(shifted(ph.where, at), "{" + slot + "} is not a slot of the slots list");
        ph.parts.push_back({true, slot});
        filled.insert(slot);
        i = ph.text.find('}', at) + 1;
      }
      for (const Word& w : words_of(std::string_view(ph.text).substr(i))) ph.parts.push_back({false, w.text});
      for (std::size_t k = 1; k < ph.parts.size(); ++k)
        if (ph.parts[k].slot && ph.parts[k - 1].slot)
          yaml_.report(ph.where, "two slots side by side cannot be told apart: put a word between them");
      if (ph.parts.empty() || ph.parts.front().slot)
        yaml_.report(ph.where, "a phrase starts with a word (the verb), not a slot");
      t.phrases.push_back(std::move(ph));
    }
    if (t.phrases.empty()) yaml_.report(n, "request " + quoted(t.name) + " has no phrases");
    Braces g = braces(t.goal);
    if (g.broken) yaml_.report(t.goal_where, "an unclosed or empty '{' in the goal");
    for (const auto& [slot, at] : g.slots)
      if (!filled.count(slot) && !kHomeValues.count(slot))
        yaml_.report(shifted(t.goal_where, at), "{" + slot + "} in the goal is filled by no phrase and is no value of the home (person)");
    for (const char* key : {"summary", "confirm"}) {
      const yaml::Node& said = n[key];
      if (!said || !said.is_scalar()) continue;
      Braces sb = braces(said.scalar());
      if (sb.broken) yaml_.report(said, std::string("an unclosed or empty '{' in the ") + key);
      for (const auto& [slot, at] : sb.slots)
        if (!filled.count(slot))
          yaml_.report(said, "{" + slot + "} in the " + key + " is filled by no phrase of the request");
    }
    r.requests.push_back(std::move(t));
  }

  // A list of entries, each one word or several ("could you"), lower case.
  std::vector<std::vector<std::string>> entries(const yaml::Node& n, const std::string& what) {
    std::vector<std::vector<std::string>> out;
    for (const yaml::Node& e : yaml_.scalars(n, what)) {
      std::vector<std::string> ws;
      for (const Word& w : words_of(e.scalar())) ws.push_back(w.text);
      if (ws.empty()) yaml_.report(e, "an empty entry in " + what);
      else out.push_back(std::move(ws));
    }
    return out;
  }

  Language language(const yaml::Node& u) {
    yaml_.keys(u, {"polite", "ignore", "synonyms", "plurals", "names"}, "understand");
    Language l;
    l.polite = entries(u["polite"], "polite");
    for (auto& e : entries(u["ignore"], "ignore")) {
      if (e.size() > 1) yaml_.report(u["ignore"], "an ignored word is one word: '" + e.front() + " ...'");
      l.ignored.insert(e.front());
    }
    if (const yaml::Node& syn = u["synonyms"]; yaml_.mapping(syn, "synonyms"))
      for (auto it = syn.entries().begin(); it != syn.entries().end(); ++it) {
        std::vector<std::string> as;
        for (const Word& w : words_of(it->first.scalar())) as.push_back(w.text);
        if (as.empty()) {
          yaml_.report(it->first, "a synonym is read as a word: this one is empty");
          continue;
        }
        for (auto& said : entries(it->second, "the synonyms of '" + it->first.scalar() + "'")) l.synonyms.emplace_back(said, as);
      }
    std::stable_sort(l.synonyms.begin(), l.synonyms.end(),
                     [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
    std::stable_sort(l.polite.begin(), l.polite.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    for (auto& e : entries(u["plurals"], "plurals")) l.plural_endings.push_back(e.front());
    if (const yaml::Node& names = u["names"]; yaml_.mapping(names, "names"))
      for (auto it = names.entries().begin(); it != names.entries().end(); ++it) {
        const std::string object = lower(it->first.scalar());
        l.name_where[object] = yaml_.at(it->first);
        for (const yaml::Node& e : yaml_.scalars(it->second, "the names of '" + object + "'")) {
          std::string name;
          for (const Word& w : words_of(e.scalar())) name += (name.empty() ? "" : " ") + w.text;
          if (name.empty()) yaml_.report(e, "an empty name of '" + object + "'");
          else l.names[object].push_back(std::move(name));
        }
      }
    std::stable_sort(l.plural_endings.begin(), l.plural_endings.end(),
                     [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
    return l;
  }

  YamlReader yaml_;
};

}  // namespace

Requests read_requests(std::string_view text, const std::string& file) { return RequestsReader(text, file).read(); }

std::string fill_goal(const std::string& goal, const std::map<std::string, std::string, std::less<>>& values) {
  std::string out;
  for (std::size_t i = 0; i < goal.size(); ++i) {
    std::size_t close = goal[i] == '{' ? goal.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      out += goal[i];
      continue;
    }
    auto it = values.find(std::string_view(goal).substr(i + 1, close - i - 1));
    if (it == values.end()) {
      out += goal[i];
      continue;
    }
    out += it->second;
    i = close;
  }
  return out;
}

namespace {

const Nameable* value_of(const Requests& requests, const SlotValues& values, std::string_view slot,
                         std::string_view object) {
  auto type = requests.slots.find(slot);
  if (type == requests.slots.end()) return nullptr;
  auto vs = values.find(type->second);
  if (vs == values.end()) return nullptr;
  for (const Nameable& n : vs->second)
    if (n.object == object) return &n;
  return nullptr;
}

}  // namespace

std::string fill_words(const std::string& text, const std::map<std::string, std::string, std::less<>>& slots,
                       const SlotValues& values, const Requests& requests) {
  std::map<std::string, std::string, std::less<>> said;
  for (const auto& [slot, object] : slots) {
    const Nameable* n = value_of(requests, values, slot, object);
    said[slot] = n && !n->said.empty() ? n->said : n && !n->names.empty() ? n->names.front() : object;
  }
  return fill_goal(text, said);
}

std::vector<Offer> offers(const Requests& requests, const SlotValues& values, const HomeValues& home,
                          const std::function<bool(const std::string& goal)>& keep) {
  std::vector<Offer> out;
  for (const RequestTemplate& t : requests.requests) {
    if (t.phrases.empty()) continue;
    const Phrase& p = t.phrases.front();
    std::vector<const Phrase::Part*> slots;
    for (const Phrase::Part& x : p.parts)
      if (x.slot) slots.push_back(&x);
    // Every combination of the slots' objects, the first slot varying slowest.
    std::vector<const std::vector<Nameable>*> choices;
    bool empty = false;
    for (const Phrase::Part* s : slots) {
      auto type = requests.slots.find(s->text);
      auto vs = type == requests.slots.end() ? values.end() : values.find(type->second);
      if (vs == values.end() || vs->second.empty()) empty = true;
      else choices.push_back(&vs->second);
    }
    if (empty) continue;
    std::vector<std::size_t> index(slots.size(), 0);
    for (;;) {
      std::map<std::string, std::string, std::less<>> filled(home.begin(), home.end());
      Offer o;
      o.by = &t;
      for (std::size_t k = 0; k < slots.size(); ++k) {
        filled[slots[k]->text] = (*choices[k])[index[k]].object;
        o.slots[slots[k]->text] = (*choices[k])[index[k]].object;
      }
      o.goal = fill_goal(t.goal, filled);
      if (!keep || keep(o.goal)) {
        std::size_t k = 0;
        for (const Phrase::Part& x : p.parts)
          o.request += (o.request.empty() ? "" : " ") + (x.slot ? filled[slots[k++]->text] : x.text);
        o.label = fill_words(t.summary.empty() ? p.text : t.summary, o.slots, values, requests);
        o.confirm = fill_words(t.confirm.empty() ? (t.summary.empty() ? p.text : t.summary) : t.confirm, o.slots, values,
                               requests);
        out.push_back(std::move(o));
      }
      std::size_t k = slots.size();
      while (k > 0 && ++index[k - 1] == choices[k - 1]->size()) index[--k] = 0;
      if (k == 0) break;
    }
  }
  return out;
}

std::vector<std::string> example_requests(const Requests& requests, const SlotValues& values, const HomeValues& home,
                                          const std::function<bool(const std::string& goal)>& keep) {
  std::vector<std::string> out;
  for (Offer& o : offers(requests, values, home, keep)) out.push_back(std::move(o.request));
  return out;
}

}  // namespace midas::package
