#include "package/requests.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "common/yaml_reader.hpp"

namespace midas::package {
namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

struct Word {
  std::string text;  // lower case
  std::size_t at;    // offset in the request
};

std::vector<Word> words_of(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) out.push_back(Word{lower(s.substr(start, i - start)), start});
  }
  // "me." or "shelf!" end a sentence: the punctuation is not part of the name.
  if (!out.empty()) {
    std::string& last = out.back().text;
    while (!last.empty() && (last.back() == '.' || last.back() == '!')) last.pop_back();
    if (last.empty()) out.pop_back();
  }
  return out;
}

[[noreturn]] void goal_error(std::size_t offset, std::string message) {
  throw InputError(Diagnostic{SourceLocation{"goal", 1, static_cast<int>(offset) + 1}, std::move(message)});
}

std::string problem_name(std::string_view request) {
  std::string out;
  for (char c : lower(request)) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (ok) out += c;
    else if (!out.empty() && out.back() != '-') out += '-';
    if (out.size() >= 60) break;
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  if (out.empty() || !(out[0] >= 'a' && out[0] <= 'z')) out = "request" + std::string(out.empty() ? "" : "-") + out;
  return out;
}

void check_pddl_goal(std::string_view s) {
  int depth = 0;
  bool any = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == ';') goal_error(i, "a PDDL goal given as a request cannot hold a comment");
    if (s[i] == '(') ++depth, any = true;
    if (s[i] == ')' && --depth < 0) goal_error(i, "this ')' closes nothing");
    if (depth == 0 && any && !is_space(s[i]) && s[i] != ')') goal_error(i, "text after the end of the PDDL goal");
  }
  if (depth > 0) goal_error(s.size(), "the PDDL goal is missing " + std::to_string(depth) + " ')'");
}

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
    const YAML::Node& root = yaml_.root();
    if (!root.IsMap()) {
      yaml_.report(root, "a requests file is a YAML mapping with 'slots' and 'requests'");
      yaml_.finish();
    }
    yaml_.keys(root, {"slots", "requests"}, "the requests file");
    if (yaml_.mapping(root["slots"], "slots"))
      for (auto it = root["slots"].begin(); it != root["slots"].end(); ++it) {
        std::string slot = it->first.Scalar();
        if (kHomeValues.count(slot)) yaml_.report(it->first, "slot " + quoted(slot) + " is a value of the home; name the slot otherwise");
        if (auto type = yaml_.text(it->second, "the slot's type")) {
          r.slots[slot] = lower(*type);  // a PDDL type: case-insensitive
          r.slot_where[slot] = yaml_.at(it->first);
        }
      }
    const YAML::Node list = root["requests"];
    if (!list || !list.IsSequence()) yaml_.report(list ? list : root, "'requests' is a list of {name, phrases, goal}");
    else
      for (const YAML::Node& n : list) request(n, r);
    yaml_.finish();
    return r;
  }

 private:
  inline static const std::set<std::string, std::less<>> kHomeValues = {"person"};

  void request(const YAML::Node& n, Requests& r) {
    if (!n.IsMap()) {
      yaml_.report(n, "a request is a mapping with name, summary, phrases and goal");
      return;
    }
    yaml_.keys(n, {"name", "summary", "phrases", "goal"}, "a request");
    RequestTemplate t;
    t.where = yaml_.at(n);
    t.name = yaml_.text(n["name"], "name").value_or("");
    t.summary = yaml_.text(n["summary"], "summary").value_or("");
    t.goal = yaml_.text(n["goal"], "goal").value_or("");
    t.goal_where = yaml_.at(n["goal"]);
    if (t.name.empty()) yaml_.report(n, "a request without a name");
    for (const RequestTemplate& other : r.requests)
      if (!t.name.empty() && other.name == t.name)
        yaml_.report(n["name"], "request " + quoted(t.name) + " is given twice (the first at line " +
                                    std::to_string(other.where.line) + ")");
    if (t.goal.empty()) yaml_.report(n, "request " + quoted(t.name) + " has no goal");
    std::set<std::string> filled;
    for (const YAML::Node& p : yaml_.scalars(n["phrases"], "phrases")) {
      Phrase ph;
      ph.text = p.Scalar();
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
    r.requests.push_back(std::move(t));
  }

  YamlReader yaml_;
};

// Words [from, to) as a name, without a leading article: "the migraine tablets" -> "migraine tablets".
std::string phrase_of(const std::vector<Word>& w, std::size_t from, std::size_t to) {
  static const std::set<std::string, std::less<>> articles = {"the", "a", "an", "my"};
  if (to > from + 1 && articles.count(w[from].text)) ++from;
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + w[i].text;
  return out;
}

const Nameable* named(const SlotValues& values, const std::string& type, const std::string& words) {
  auto it = values.find(type);
  if (it == values.end()) return nullptr;
  for (const Nameable& v : it->second)
    if (std::find(v.names.begin(), v.names.end(), words) != v.names.end()) return &v;
  return nullptr;
}

// One way the words fill a phrase: for each slot, the words [from, to) it takes.
struct Fit {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
};

// Every way the words fit the phrase's literal words, slots taking one word or more.
void fits(const Phrase& p, std::size_t part, const std::vector<Word>& w, std::size_t at, Fit& fit, std::vector<Fit>& out) {
  if (part == p.parts.size()) {
    if (at == w.size()) out.push_back(fit);
    return;
  }
  const Phrase::Part& x = p.parts[part];
  if (!x.slot) {
    if (at < w.size() && w[at].text == x.text) fits(p, part + 1, w, at + 1, fit, out);
    return;
  }
  for (std::size_t end = at + 1; end <= w.size(); ++end) {
    fit.spans.emplace_back(at, end);
    fits(p, part + 1, w, end, fit, out);
    fit.spans.pop_back();
  }
}

std::string slot_names(const Phrase& p) {
  std::string out;
  for (const Phrase::Part& x : p.parts) {
    std::string t = x.text;
    if (x.slot) std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::toupper(c); });
    out += (out.empty() ? "" : " ") + t;
  }
  return out;
}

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

Understood understand(const Requests& requests, std::string_view request, const SlotValues& values,
                      const HomeValues& home) {
  Understood u;
  u.request = std::string(request);
  std::size_t first = 0;
  while (first < request.size() && is_space(request[first])) ++first;
  if (first < request.size() && request[first] == '(') {
    check_pddl_goal(request);
    std::string_view body = request.substr(first);
    while (!body.empty() && is_space(body.back())) body.remove_suffix(1);
    u.goal = std::string(body);
    u.problem_name = "goal";
    return u;
  }
  std::vector<Word> w = words_of(request);
  if (w.empty()) {
    std::vector<std::string> examples = example_requests(requests, values, home);
    goal_error(0, "the goal is empty: say what to do, e.g. " +
                      (examples.empty() ? std::string("a PDDL goal in parentheses") : quoted(examples.front())));
  }
  u.problem_name = problem_name(request);
  // The first phrase whose every slot names a known object wins; failing that, the first fit
  // says which name it does not know.
  std::optional<Diagnostic> unknown;
  for (const RequestTemplate& t : requests.requests)
    for (const Phrase& p : t.phrases) {
      std::vector<Fit> all;
      Fit fit;
      fits(p, 0, w, 0, fit, all);
      for (const Fit& f : all) {
        std::map<std::string, std::string, std::less<>> filled(home.begin(), home.end());
        std::size_t k = 0;
        bool ok = true;
        for (const Phrase::Part& x : p.parts) {
          if (!x.slot) continue;
          auto [from, to] = f.spans[k++];
          std::string words = phrase_of(w, from, to);
          auto type = requests.slots.find(x.text);
          const Nameable* v = type == requests.slots.end() ? nullptr : named(values, type->second, words);
          if (v) {
            filled[x.text] = v->object;
            continue;
          }
          ok = false;
          if (!unknown) {
            std::string known;
            if (type != requests.slots.end())
              if (auto vs = values.find(type->second); vs != values.end())
                for (const Nameable& n : vs->second) known += (known.empty() ? "" : ", ") + n.object;
            unknown = Diagnostic{SourceLocation{"goal", 1, static_cast<int>(w[from].at) + 1},
                                 "unknown " + x.text + " " + quoted(words) + " (known " + x.text + "s: " +
                                     (known.empty() ? "none" : known) + ")"};
          }
          break;
        }
        if (!ok) continue;
        u.by = &t;
        u.goal = fill_goal(t.goal, filled);
        for (const Phrase::Part& x : p.parts)
          if (x.slot) u.slots[x.text] = filled[x.text];
        return u;
      }
    }
  if (unknown) throw InputError(*unknown);
  std::string say;
  for (const RequestTemplate& t : requests.requests)
    if (!t.phrases.empty()) say += quoted(slot_names(t.phrases.front())) + ", ";
  goal_error(w[0].at, "cannot read the goal " + quoted(request) + ": say " + say + "or give a PDDL goal in parentheses");
}

std::vector<std::string> example_requests(const Requests& requests, const SlotValues& values, const HomeValues& home,
                                          const std::function<bool(const std::string& goal)>& keep) {
  std::vector<std::string> out;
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
      for (std::size_t k = 0; k < slots.size(); ++k) filled[slots[k]->text] = (*choices[k])[index[k]].object;
      std::string goal = fill_goal(t.goal, filled);
      if (!keep || keep(goal)) {
        std::string text;
        std::size_t k = 0;
        for (const Phrase::Part& x : p.parts) text += (text.empty() ? "" : " ") + (x.slot ? filled[slots[k++]->text] : x.text);
        out.push_back(std::move(text));
      }
      std::size_t k = slots.size();
      while (k > 0 && ++index[k - 1] == choices[k - 1]->size()) index[--k] = 0;
      if (k == 0) break;
    }
  }
  return out;
}

}  // namespace midas::package
