// Everything the person reads is in the package's words (issue 19.1, 19.4): the goals offered,
// the request said back, each step's sentence, the display's messages and the replans told,
// for examples/sam and examples/caddy, with faults that make the robot replan. A text fails
// when it carries a PDDL name of the package (an object, a constant, an operator, a predicate
// or a type of its domain and home problem) that is no word of the person's vocabulary (the
// words words.yaml gives the objects, and the world's labels).
#include <gtest/gtest.h>

#include <cctype>
#include <set>
#include <string>
#include <vector>

#include "package/person_text.hpp"
#include "package/robot_package.hpp"
#include "supervisor/mission.hpp"
#include "supervisor/told_in_words.hpp"
#include "../support/simulated_mission.hpp"

namespace {

using namespace midas;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Words as names are written: letters, digits, '-' and '_'.
std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::string t;
  for (char c : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') {
      t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!t.empty()) {
      while (!t.empty() && (t.back() == '-' || t.back() == '_')) t.pop_back();
      out.push_back(t);
      t.clear();
    }
  }
  return out;
}

// The package's PDDL names that are not the person's words.
struct Forbidden {
  std::set<std::string> names;
  explicit Forbidden(const package::RobotPackage& pkg) {
    std::set<std::string> vocabulary;
    auto speak = [&](const std::string& words) {
      for (const std::string& t : tokens(words)) vocabulary.insert(t);
      // "living-room" said as "living room": the hyphenated name is not the person's word.
    };
    for (const auto& [name, words] : pkg.words.objects) speak(words);
    for (const world::Item& i : pkg.world.items) speak(i.label);
    speak(pkg.world.person.name);
    auto name = [&](const std::string& n) {
      if (!vocabulary.count(lower(n))) names.insert(lower(n));
    };
    for (const pddl::TypedName& c : pkg.domain.constants) name(c.name);
    for (const pddl::TypedName& o : package::home_problem(pkg, "(and)").objects) name(o.name);
    for (const pddl::Action& a : pkg.domain.actions) name(a.name);
    for (const pddl::Predicate& p : pkg.domain.predicates) name(p.name);
    for (const auto& t : pkg.domain.types)
      if (t.name != "object") name(t.name);
  }
  // The first PDDL name in `text`, or "".
  std::string in(const std::string& text) const {
    for (const std::string& t : tokens(text))
      if (names.count(t)) return t;
    return "";
  }
};

// What the person reads of a run: the display's messages but the engineer's agent status, each
// step's person sentence, each replan's sentence.
struct PersonReads : supervisor::MissionObserver {
  std::vector<std::string> texts;
  int replans = 0;
  void planned(const supervisor::MissionPlan& p) override {
    for (const auto& s : p.said) texts.push_back(s.person);
  }
  void replanned(std::string_view, int, const supervisor::MissionPlan& p) override {
    ++replans;
    EXPECT_FALSE(p.told.empty());
    texts.push_back(p.told);
    planned(p);
  }
  void message(std::string_view kind, std::string_view text, supervisor::Duration) override {
    if (kind == "display" && text.rfind("agent ", 0) != 0) texts.emplace_back(text);
  }
  void finished(const supervisor::MissionReport& r) override {
    for (const std::string& m : r.messages)
      if (m.rfind("agent ", 0) != 0) texts.push_back(m);
  }
};

struct MissionCase {
  const char* package;
  const char* goal;
  std::vector<std::string> faults;
  bool replans;
};

std::string dir(const char* package) { return std::string(MIDAS_SOURCE_DIR) + "/examples/" + package; }

TEST(PersonWords, TheForbiddenNamesAreThePackagesOwn) {
  Forbidden sam(package::load_robot_package(dir("sam")));
  for (const char* n : {"migralgine", "pt5", "ptrt", "kitchen-door", "move-mobile-base", "in-scene", "abm"})
    EXPECT_TRUE(sam.names.count(n)) << n;
  // The person's own words are no PDDL name, even where a name is the same word.
  for (const char* w : {"table", "book", "glass", "kitchen"}) EXPECT_FALSE(sam.names.count(w)) << w;
  EXPECT_EQ(sam.in("I am going to pt5"), "pt5");
  EXPECT_EQ(sam.in("I am going to your armchair"), "");
  Forbidden caddy(package::load_robot_package(dir("caddy")));
  for (const char* n : {"stove", "hallway", "side-table", "told-ready", "ask-to-load-from"})
    EXPECT_TRUE(caddy.names.count(n)) << n;
}

TEST(PersonWords, PersonTextSaysTheNamesInWords) {
  package::RobotPackage pkg = package::load_robot_package(dir("sam"));
  package::PersonText person(pkg, package::home_problem(pkg, "(and)"));
  EXPECT_EQ(person.say("the kitchen-door is closed"), "the kitchen door is closed");
  EXPECT_EQ(person.say("Looking for the migralgine on the table"), "Looking for the migraine tablets on the kitchen table");
  EXPECT_EQ(person.say("The migralgine is yours"), "The migraine tablets are yours");
  EXPECT_EQ(person.say("I am going to pt5."), "I am going to your armchair.");
  // What is said already stays as it is.
  EXPECT_EQ(person.say("the kitchen table"), "the kitchen table");
  EXPECT_EQ(person.say(person.say("the migralgine is on the counter")), "the migraine tablets are on the kitchen counter");
}

TEST(PersonWords, NoTextForThePersonCarriesAPddlName) {
  const std::vector<MissionCase> runs = {
      {"sam", "bring migralgine to the person", {}, false},
      {"sam", "hand the glass to the person", {}, false},
      {"sam", "put the book on the table", {}, false},
      {"sam", "bring migralgine to the person", {"door-closed=kitchen-door"}, true},
      {"sam", "bring migralgine to the person", {"object-moved=migralgine:counter"}, true},
      {"sam", "bring migralgine to the person", {"arm-fails"}, true},
      {"sam", "bring migralgine to the person", {"object-missing=migralgine"}, true},
      {"caddy", "help me make tea", {}, false},
      {"caddy", "help me make tea", {"door-stuck=kitchen-door"}, true},
      {"caddy", "take the plate to the dining table", {}, false},
  };
  for (const MissionCase& run : runs) {
    package::RobotPackage pkg = package::load_robot_package(dir(run.package));
    Forbidden forbidden(pkg);
    supervisor::MissionOptions o = midas::testing::simulated();
    o.faults = run.faults;
    supervisor::Mission mission(dir(run.package), o);
    PersonReads reads;
    // What the page offers and says back.
    for (const supervisor::Mission::Offered& g : mission.offered_goals()) {
      reads.texts.push_back(g.label);
      reads.texts.push_back(g.confirm);
    }
    mission.run(run.goal, reads);
    const std::string what = std::string(run.package) + " '" + run.goal + "'" +
                             (run.faults.empty() ? "" : " with " + run.faults.front());
    EXPECT_EQ(reads.replans > 0, run.replans) << what;
    EXPECT_GT(reads.texts.size(), 5u) << what;
    for (const std::string& t : reads.texts) EXPECT_EQ(forbidden.in(t), "") << what << ": " << t;
  }
}

// A replan is told with why and what is new ("The kitchen door is closed; I am going ...").
TEST(PersonWords, AReplanIsToldWithWhyAndWhatIsNew) {
  supervisor::MissionOptions o = midas::testing::simulated();
  o.faults = {"door-closed=kitchen-door"};
  supervisor::Mission mission(dir("sam"), o);
  PersonReads reads;
  supervisor::MissionReport r = mission.run("bring migralgine to the person", reads);
  EXPECT_EQ(r.outcome, supervisor::MissionOutcome::GoalReached);
  ASSERT_EQ(reads.replans, 1);
  std::string told;
  for (const std::string& t : reads.texts)
    if (t.rfind("The kitchen door is closed; ", 0) == 0) told = t;
  EXPECT_NE(told, "") << "no replan sentence";
  EXPECT_EQ(told, "The kitchen door is closed; I am opening the kitchen door");
}

}  // namespace
