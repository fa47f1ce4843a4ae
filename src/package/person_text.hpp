#pragma once
// Sentences for the person in the package's words (words.yaml, docs/robot-package.md): a text
// written with the home's PDDL names ("Looking for the keys on the hall-shelf", "the
// front-door is closed") said with the person's words for each ("Looking for your house keys
// on the shelf in the hall", "the front door is closed").
//
//   PersonText person(package);
//   person.say("the w5 is free");   // "your armchair is free"
#include <map>
#include <set>
#include <string>
#include <string_view>

#include "pddl/ast.hpp"

namespace midas::package {

struct RobotPackage;

class PersonText {
 public:
  PersonText() = default;
  // The names of the package's home: the domain's constants, the objects of `home` (the
  // package's home problem, package::home_problem) and the world's rooms, doors, waypoints,
  // scenes and items, each with its words (words.yaml, else the world's label, else the name with
  // '-' read as a space).
  PersonText(const RobotPackage& package, const pddl::Problem& home);

  // `text` with each name (a whole word, hyphens included, any case) in the person's words. An
  // article before a name whose words bring their own ("the" + "your armchair") is dropped, a
  // name already said in its words ("the kitchen table") is left, and "is" after a plural
  // ("the migraine tablets is") becomes "are".
  std::string say(std::string_view text) const;

  // The names it replaces, lower case, with their words.
  const std::map<std::string, std::string, std::less<>>& names() const { return words_; }

 private:
  std::map<std::string, std::string, std::less<>> words_;
};

}  // namespace midas::package
