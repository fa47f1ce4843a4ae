#pragma once
// The requests a robot package understands (requests.yaml, docs/robot-package.md): phrases of
// words and {slot}s, each with the goal it means, a PDDL formula over the slots. Reading a
// person's request finds the phrase it says and fills the goal with the objects it names.
#include <functional>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::package {

struct Phrase {
  struct Part {
    bool slot = false;
    std::string text;  // the word (lower case), or the slot's name
  };
  std::vector<Part> parts;
  std::string text;  // as written
  SourceLocation where;
};

struct RequestTemplate {
  std::string name;     // bring
  // What it does, for the person, as the page offers it ("Bring it to me (to where I sit)",
  // "Put it on {scene}": {slot}s become the objects' words); and the request said back to the
  // person to confirm it ("Bring {item} to me, where I sit"). Empty confirm: the summary.
  std::string summary;
  std::string confirm;
  std::vector<Phrase> phrases;
  std::string goal;     // "(position {item} {person})"
  // Asked while the robot is busy, it preempts the running request ("stop and come to me")
  // instead of waiting in the queue (docs/supervisor.md, "Requests while busy").
  bool urgent = false;
  SourceLocation where;
  SourceLocation goal_where;
};

// How the package's language is read (requests.yaml's `understand:`), docs/robot-package.md:
// polite wrappings dropped at either end ("could you", "please"), words dropped anywhere
// ("the", "a"), synonyms read as the word the phrases use ("fetch" as "bring"), plural endings.
// Every word lower case; a multi-word entry is a list of words.
struct Language {
  std::vector<std::vector<std::string>> polite;
  std::set<std::string, std::less<>> ignored;
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> synonyms;  // said -> read as; longest first
  std::vector<std::string> plural_endings;  // "es", "s": longest first
  // More names of the home's objects, by object name ("keys": "house keys", "key ring").
  std::map<std::string, std::vector<std::string>, std::less<>> names;
  std::map<std::string, SourceLocation, std::less<>> name_where;  // where each object's list is
};

struct Requests {
  std::string file;
  Language language;
  std::map<std::string, std::string, std::less<>> slots;  // slot -> the PDDL type of its objects
  std::map<std::string, SourceLocation, std::less<>> slot_where;
  std::vector<RequestTemplate> requests;
};

// Reads requests.yaml. Throws InputError with every problem at file:line:col: YAML, unknown
// keys, a phrase with an undeclared slot or an unclosed brace, a goal naming a slot that its
// phrases do not fill (or that is not a home value), two requests of one name.
Requests read_requests(std::string_view text, const std::string& file);

// An object a slot may name, with the words the person may use for it (its name, its label).
struct Nameable {
  std::string object;
  std::vector<std::string> names;  // lower case, words separated by one space
  std::string said;                // the person's words for it ("the migraine tablets"); empty: the first name
  // Names that also stand for other objects (the room it stands in: "the kitchen"): a request
  // naming one of several objects so is asked back ("did you mean ...").
  std::vector<std::string> aliases;
};
using SlotValues = std::map<std::string, std::vector<Nameable>, std::less<>>;  // by PDDL type

// The home's values a goal may use besides the slots ({person}: the person's waypoint).
using HomeValues = std::map<std::string, std::string, std::less<>>;

// The slots' words in a goal template: "{item}" -> the object's name; unknown slots stay.
std::string fill_goal(const std::string& goal, const std::map<std::string, std::string, std::less<>>& values);

struct Understood {
  std::string goal;          // the PDDL goal
  std::string problem_name;  // a PDDL name made from the request
  std::string request;       // as given
  const RequestTemplate* by = nullptr;  // null: a PDDL goal given as it is
  std::map<std::string, std::string, std::less<>> slots;  // slot -> object
  std::string said;  // the request in the person's words (its confirm sentence); empty for a PDDL goal
};

// Reads a request: a phrase of the package in the package's language (its polite forms, ignored
// words, synonyms and plurals; case and punctuation ignored), or a PDDL goal in parentheses,
// passed through. Throws InputError located at field "goal" (column: where in the request), in
// the person's words: the unknown thing and what the slot knows; "did you mean ..." for a small
// typo or a name that stands for several objects; what the robot can do for a request no
// phrase reads.
Understood understand(const Requests& requests, std::string_view request, const SlotValues& values,
                      const HomeValues& home);

// A request of each kind for each value of its slots (its first phrase, objects by name), in
// the package's order; `keep` drops those whose goal it rejects (one that already holds).
std::vector<std::string> example_requests(const Requests& requests, const SlotValues& values, const HomeValues& home,
                                          const std::function<bool(const std::string& goal)>& keep = {});

// The same requests as the person is offered them: the request to submit, its kind, its slots'
// objects, and its summary and confirm sentence with the objects' words.
struct Offer {
  std::string request;  // "bring keys to the person"
  const RequestTemplate* by = nullptr;
  std::map<std::string, std::string, std::less<>> slots;  // slot -> object
  std::string goal;
  std::string label;    // "Put it on the kitchen table"
  std::string confirm;  // "Put the migraine tablets on the kitchen table"
};
std::vector<Offer> offers(const Requests& requests, const SlotValues& values, const HomeValues& home,
                          const std::function<bool(const std::string& goal)>& keep = {});

// A template's {slot}s filled with the person's words for the objects (`said`, else the name).
std::string fill_words(const std::string& text, const std::map<std::string, std::string, std::less<>>& slots,
                       const SlotValues& values, const Requests& requests);

}  // namespace midas::package
