#pragma once
// The requests a robot package understands (requests.yaml, docs/robot-package.md): phrases of
// words and {slot}s, each with the goal it means, a PDDL formula over the slots. Reading a
// person's request finds the phrase it says and fills the goal with the objects it names.
#include <functional>
#include <map>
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
  std::string summary;  // what it does, for the person ("Bring it to me")
  std::vector<Phrase> phrases;
  std::string goal;     // "(position {item} {person})"
  SourceLocation where;
  SourceLocation goal_where;
};

struct Requests {
  std::string file;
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
};

// Reads a request: a phrase of the package (words compared case-insensitively, "the", "a",
// "an" or "my" before a slot's words allowed, a final "." or "!" ignored), or a PDDL goal in
// parentheses, passed through. Throws InputError located at field "goal" (column: where in the
// request) naming the unknown object and those the slot knows, or the phrases it can read.
Understood understand(const Requests& requests, std::string_view request, const SlotValues& values,
                      const HomeValues& home);

// A request of each kind for each value of its slots (its first phrase, objects by name), in
// the package's order; `keep` drops those whose goal it rejects (one that already holds).
std::vector<std::string> example_requests(const Requests& requests, const SlotValues& values, const HomeValues& home,
                                          const std::function<bool(const std::string& goal)>& keep = {});

}  // namespace midas::package
