// Reading a person's request against the package's phrases, in the package's language
// (requests.yaml's `understand:`): the request loses its polite wrappings, request, phrases and
// names lose the words that change nothing, then the phrase's literal words and slots are fitted
// to the request's words: a literal word matches itself (plurals compared by stem) or any
// synonym the package gives for it, each reading tried. A fit costs one for each small typo it
// needs; an unknown name costs more than any typo, so that the error names the unknown thing
// only when nothing reads better.
#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <set>

#include "package/request_text.hpp"
#include "package/requests.hpp"

namespace midas::package {
namespace {

using text::goal_error;
using text::is_space;
using text::lower;
using text::quoted;
using text::Word;

constexpr std::size_t kMaxWords = 40;  // a request is a sentence, not a text
// A slot that names nothing known costs this and one more per word it takes, so that the fit
// that leaves the fewest words unexplained wins ("bring the book to the attic": the attic is
// unknown, not "book to the attic").
constexpr int kUnknown = 100;
constexpr int kMaxTypos = 2;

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

// Words of a request: white space, punctuation and hyphens part them ("me?", "please,",
// "living-room" as "living room", as object names are read); an apostrophe stays ("i'd").
std::vector<Word> tokens(std::string_view s) {
  auto separates = [](unsigned char c) {
    return std::isspace(c) || c == ',' || c == '.' || c == '!' || c == '?' || c == ';' || c == ':' || c == '"' ||
           c == '-' || c == '_';
  };
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && separates(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t start = i;
    while (i < s.size() && !separates(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) out.push_back(Word{lower(s.substr(start, i - start)), start});
  }
  return out;
}

bool starts_with(const std::vector<Word>& w, std::size_t at, const std::vector<std::string>& seq) {
  if (at + seq.size() > w.size()) return false;
  for (std::size_t k = 0; k < seq.size(); ++k)
    if (w[at + k].text != seq[k]) return false;
  return true;
}

// The package's language applied to a run of words.
class Reading {
 public:
  // The synonyms are read without the ignored words, as the request and the phrases are.
  explicit Reading(const Language& l) : l_(l) {
    auto plain_of = [&](const std::vector<std::string>& ws) {
      std::vector<std::string> out;
      for (const std::string& x : ws)
        if (!l_.ignored.count(x)) out.push_back(x);
      return out;
    };
    for (const auto& entry : l_.synonyms) {
      std::vector<std::string> said = plain_of(entry.first), as = plain_of(entry.second);
      if (!said.empty() && !as.empty()) synonyms_.emplace_back(std::move(said), std::move(as));
    }
  }

  // Polite wrappings off both ends, as often as they come ("could you please ... thank you").
  void unwrap(std::vector<Word>& w) const {
    for (bool again = true; again && !w.empty();) {
      again = false;
      for (const auto& p : l_.polite) {
        if (p.size() < w.size() && starts_with(w, 0, p)) {
          w.erase(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(p.size()));
          again = true;
          break;
        }
        if (p.size() < w.size() && starts_with(w, w.size() - p.size(), p)) {
          w.erase(w.end() - static_cast<std::ptrdiff_t>(p.size()), w.end());
          again = true;
          break;
        }
      }
    }
  }

  // The words that change nothing dropped ("the", "a"): from a request, a phrase or a name alike.
  std::vector<Word> plain(std::vector<Word> w) const {
    w.erase(std::remove_if(w.begin(), w.end(), [&](const Word& x) { return l_.ignored.count(x.text) > 0; }), w.end());
    return w;
  }

  std::vector<std::string> plain_words(std::string_view s) const {
    std::vector<std::string> out;
    for (Word& w : plain(tokens(s))) out.push_back(std::move(w.text));
    return out;
  }

  // The same word, or the same but for a plural ending ("keys", "key"; "boxes", "box").
  bool same(const std::string& a, const std::string& b) const {
    if (a == b) return true;
    for (const std::string& x : variants(a))
      for (const std::string& y : variants(b))
        if (x == y) return true;
    return false;
  }

  // Synonyms: the person's words (`said`) read as the phrase's (`as`). A word may stand for
  // several ("take": bring or put); each reading is tried, so none hides another.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>>& synonyms() const {
    return synonyms_;
  }

 private:
  std::vector<std::string> variants(const std::string& w) const {
    std::vector<std::string> out{w};
    for (const std::string& e : l_.plural_endings)
      if (w.size() >= e.size() + 3 && w.compare(w.size() - e.size(), e.size(), e) == 0)
        out.push_back(w.substr(0, w.size() - e.size()));
    return out;
  }
  const Language& l_;
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> synonyms_;
};

// Edit distance with transpositions ("teh"), given up beyond `limit` (returns limit + 1).
int distance(const std::string& a, const std::string& b, int limit) {
  const int n = static_cast<int>(a.size()), m = static_cast<int>(b.size());
  if (std::abs(n - m) > limit || n > 64 || m > 64) return limit + 1;
  std::vector<std::vector<int>> d(static_cast<std::size_t>(n + 1), std::vector<int>(static_cast<std::size_t>(m + 1)));
  auto at = [&](int i, int j) -> int& { return d[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]; };
  for (int i = 0; i <= n; ++i) at(i, 0) = i;
  for (int j = 0; j <= m; ++j) at(0, j) = j;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      int cost = a[static_cast<std::size_t>(i - 1)] == b[static_cast<std::size_t>(j - 1)] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[static_cast<std::size_t>(i - 1)] == b[static_cast<std::size_t>(j - 2)] &&
          a[static_cast<std::size_t>(i - 2)] == b[static_cast<std::size_t>(j - 1)])
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return std::min(at(n, m), limit + 1);
}

// How many letters a typo may change in a word or name of this length: none in a short word
// ("to", "on" are other words), one from four letters, two from eight.
int typo_allowance(std::size_t length) { return length >= 8 ? 2 : length >= 4 ? 1 : 0; }

std::string joined(const std::vector<std::string>& ws) {
  std::string out;
  for (const std::string& w : ws) out += (out.empty() ? "" : " ") + w;
  return out;
}

// A slot's objects by the words the person may use for them, without the ignored words.
struct Name {
  std::vector<std::string> words;
  const Nameable* object;
};

// What a slot's words name: the objects (several when the name stands for several), and at what
// cost (0 exact, 1 a typo away, above kUnknown nothing).
struct Named {
  std::vector<const Nameable*> objects;
  int cost = 0;
};

struct Filled {
  std::string slot;
  std::size_t from = 0, to = 0;  // the request's words it took
  Named named;
};

struct Fit {
  const RequestTemplate* by = nullptr;
  const Phrase* phrase = nullptr;
  int cost = 0;
  std::vector<Filled> slots;
};

class Matcher {
 public:
  Matcher(const Requests& r, const SlotValues& values, const std::vector<Word>& w)
      : r_(r), read_(r.language), w_(w) {
    for (const auto& [slot, type] : r.slots) {
      auto vs = values.find(type);
      if (vs == values.end()) continue;
      std::vector<Name>& names = names_[slot];
      for (const Nameable& n : vs->second) {
        for (const std::string& s : n.names) names.push_back({read_.plain_words(s), &n});
        if (!n.said.empty()) names.push_back({read_.plain_words(n.said), &n});
        for (const std::string& s : n.aliases) names.push_back({read_.plain_words(s), &n});
        if (auto more = r.language.names.find(n.object); more != r.language.names.end())
          for (const std::string& s : more->second) names.push_back({read_.plain_words(s), &n});
      }
    }
  }

  // Every phrase of every request fitted, the cheapest fit of each kept; in the package's order.
  std::vector<Fit> fits() {
    std::vector<Fit> out;
    for (const RequestTemplate& t : r_.requests)
      for (const Phrase& p : t.phrases) {
        best_ = std::nullopt;
        Fit f;
        f.by = &t;
        f.phrase = &p;
        std::vector<Part> parts = plain_parts(p);
        fit(parts, 0, 0, f);
        if (best_) out.push_back(*best_);
      }
    return out;
  }

 private:
  struct Part {
    bool slot;
    std::string text;
  };

  // The phrase's literal words without the ignored ones, as the request's.
  std::vector<Part> plain_parts(const Phrase& p) const {
    std::vector<Part> out;
    for (const Phrase::Part& x : p.parts) {
      if (x.slot) {
        out.push_back({true, x.text});
        continue;
      }
      for (Word& w : read_.plain(tokens(x.text))) out.push_back({false, std::move(w.text)});
    }
    return out;
  }

  // Whether parts [part, part + as.size()) are the literal words `as`.
  static bool literal_run(const std::vector<Part>& parts, std::size_t part, const std::vector<std::string>& as) {
    if (part + as.size() > parts.size()) return false;
    for (std::size_t k = 0; k < as.size(); ++k)
      if (parts[part + k].slot || parts[part + k].text != as[k]) return false;
    return true;
  }

  void fit(const std::vector<Part>& parts, std::size_t part, std::size_t at, Fit& f) {
    if (f.cost > 2 * kUnknown + 2 * static_cast<int>(kMaxWords) || (best_ && f.cost >= best_->cost)) return;
    if (part == parts.size()) {
      if (at == w_.size()) best_ = f;
      return;
    }
    const Part& x = parts[part];
    if (!x.slot) {
      // The person's synonym of the phrase's words ("fetch" for "bring", "hand over" for "hand").
      for (const auto& [said, as] : read_.synonyms())
        if (literal_run(parts, part, as) && starts_with(w_, at, said)) fit(parts, part + as.size(), at + said.size(), f);
      if (at >= w_.size()) return;
      int cost = read_.same(w_[at].text, x.text) ? 0 : typo(w_[at].text, x.text);
      if (cost > 1) return;
      f.cost += cost;
      fit(parts, part + 1, at + 1, f);
      f.cost -= cost;
      return;
    }
    for (std::size_t end = at + 1; end <= w_.size(); ++end) {
      Filled s{x.text, at, end, named(x.text, at, end)};
      f.cost += s.named.cost;
      f.slots.push_back(std::move(s));
      fit(parts, part + 1, end, f);
      f.cost -= f.slots.back().named.cost;
      f.slots.pop_back();
    }
  }

  int typo(const std::string& said, const std::string& word) const {
    int allowed = typo_allowance(word.size());
    if (allowed == 0) return kUnknown;  // no typo in a short word ("to", "on")
    return distance(said, word, 1) <= 1 ? 1 : kUnknown;
  }

  // name(), once per slot and span: every phrase and every fit asks the same again.
  const Named& named(const std::string& slot, std::size_t from, std::size_t to) {
    auto key = std::make_tuple(slot, from, to);
    auto it = memo_.find(key);
    if (it == memo_.end()) it = memo_.emplace(key, name(slot, from, to)).first;
    return it->second;
  }

  Named name(const std::string& slot, std::size_t from, std::size_t to) const {
    Named out;
    out.cost = kUnknown + static_cast<int>(to - from);
    auto it = names_.find(slot);
    if (it == names_.end()) return out;
    std::vector<std::string> said;
    for (std::size_t i = from; i < to; ++i) said.push_back(w_[i].text);
    auto add = [&](const Nameable* n) {
      if (std::find(out.objects.begin(), out.objects.end(), n) == out.objects.end()) out.objects.push_back(n);
    };
    for (const Name& n : it->second) {
      if (n.words.size() != said.size()) continue;
      bool same = true;
      for (std::size_t k = 0; k < said.size() && same; ++k) same = read_.same(said[k], n.words[k]);
      if (same) add(n.object);
    }
    if (!out.objects.empty()) {
      out.cost = 0;
      return out;
    }
    // A small typo: the nearest names within the allowance of their length.
    const std::string text = joined(said);
    int best = kMaxTypos + 1;
    for (const Name& n : it->second) {
      std::string name = joined(n.words);
      int allowed = typo_allowance(name.size());
      if (allowed == 0) continue;
      int d = distance(text, name, allowed);
      if (d > allowed || d > best) continue;
      if (d < best) out.objects.clear();
      best = d;
      add(n.object);
    }
    if (!out.objects.empty()) out.cost = best;
    return out;
  }

  const Requests& r_;
  Reading read_;
  const std::vector<Word>& w_;
  std::map<std::string, std::vector<Name>, std::less<>> names_;
  std::optional<Fit> best_;
  std::map<std::tuple<std::string, std::size_t, std::size_t>, Named> memo_;
};

std::string said_of(const Nameable& n) { return !n.said.empty() ? n.said : n.names.empty() ? n.object : n.names.front(); }

// "a, b and c"
std::string list_of(const std::vector<std::string>& xs, const char* last = " and ") {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i == 0 ? "" : i + 1 == xs.size() ? last : ", ") + xs[i];
  return out;
}

// The phrase as written with the slots in the person's words: what the person could have said.
std::string in_words(const Fit& f, const std::map<std::string, const Nameable*, std::less<>>& chosen) {
  std::map<std::string, std::string, std::less<>> said;
  for (const auto& [slot, n] : chosen) said[slot] = said_of(*n);
  return fill_goal(f.phrase->text, said);
}

// A request's summary with each {slot} as the slot's objects: "Put it on the kitchen table or
// the bedroom shelf".
std::string summary_in_words(const RequestTemplate& t, const Requests& requests, const SlotValues& values) {
  std::map<std::string, std::string, std::less<>> said;
  for (const auto& [slot, type] : requests.slots) {
    std::vector<std::string> all;
    if (auto vs = values.find(type); vs != values.end())
      for (const Nameable& n : vs->second) all.push_back(said_of(n));
    said[slot] = list_of(all, " or ");
  }
  return fill_goal(!t.summary.empty() ? t.summary : t.phrases.empty() ? t.name : t.phrases.front().text, said);
}

}  // namespace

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
  const std::vector<Offer> examples = offers(requests, values, home);
  const std::string example = examples.empty() ? std::string("a PDDL goal in parentheses")
                                               : quoted(fill_words(examples.front().by->phrases.front().text,
                                                                   examples.front().slots, values, requests));
  std::vector<Word> w = tokens(request);
  if (w.size() > kMaxWords)
    goal_error(w[kMaxWords].at, "the request is too long (more than " + std::to_string(kMaxWords) +
                                    " words): say what to do in one short sentence, e.g. " + example);
  Reading read(requests.language);
  read.unwrap(w);
  w = read.plain(std::move(w));
  if (w.empty()) goal_error(0, "the request is empty: say what to do, e.g. " + example);
  u.problem_name = problem_name(request);

  std::vector<Fit> all = Matcher(requests, values, w).fits();
  const Fit* best = nullptr;
  for (const Fit& f : all)
    if (!best || f.cost < best->cost) best = &f;

  if (!best) {
    // Nothing reads it: what the robot can do instead, as the page offers it.
    std::vector<std::string> can;
    for (const RequestTemplate& t : requests.requests) can.push_back(quoted(summary_in_words(t, requests, values)));
    goal_error(w[0].at, "I cannot do " + quoted(std::string(request.substr(first))) + ". I can: " +
                            (can.empty() ? std::string("nothing yet") : list_of(can, " or ")) + ". Say, for example, " +
                            example + ".");
  }
  std::map<std::string, const Nameable*, std::less<>> chosen;
  for (const Filled& s : best->slots) {
    if (s.named.objects.empty()) {
      // The unknown thing, and what the slot knows.
      std::vector<std::string> known;
      auto type = requests.slots.find(s.slot);
      if (type != requests.slots.end())
        if (auto vs = values.find(type->second); vs != values.end())
          for (const Nameable& n : vs->second) known.push_back(said_of(n));
      std::string words;
      for (std::size_t i = s.from; i < s.to; ++i) words += (words.empty() ? "" : " ") + w[i].text;
      goal_error(w[s.from].at, "I do not know " + quoted(words) + ". " +
                                   (known.empty() ? std::string("I know nothing of that kind here.")
                                                  : "I know " + list_of(known) + "."));
    }
    chosen[s.slot] = s.named.objects.front();
  }
  // A name of several objects ("the kitchen": its table and its counter): asked back.
  for (const Filled& s : best->slots)
    if (s.named.objects.size() > 1) {
      std::vector<std::string> options;
      for (const Nameable* n : s.named.objects) {
        auto c = chosen;
        c[s.slot] = n;
        options.push_back(quoted(in_words(*best, c)));
      }
      goal_error(w[s.from].at, "Did you mean " + list_of(options, " or ") + "?");
    }
  if (best->cost > 0) goal_error(w[0].at, "Did you mean " + quoted(in_words(*best, chosen)) + "?");

  std::map<std::string, std::string, std::less<>> filled(home.begin(), home.end());
  for (const auto& [slot, n] : chosen) {
    filled[slot] = n->object;
    u.slots[slot] = n->object;
  }
  u.by = best->by;
  u.goal = fill_goal(best->by->goal, filled);
  const std::string& confirm = !u.by->confirm.empty() ? u.by->confirm : u.by->summary;
  u.said = fill_words(confirm.empty() ? best->phrase->text : confirm, u.slots, values, requests);
  return u;
}

}  // namespace midas::package
