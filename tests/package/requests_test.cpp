// A package's requests (requests.yaml): reading the person's words into goals, the errors that
// name what is unknown, the examples, and the file's own errors.
#include <gtest/gtest.h>

#include "common/files.hpp"
#include "package/requests.hpp"

namespace {

using namespace midas;
using namespace midas::package;

const std::string kSam = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";

const Requests& sam_requests() {
  static const Requests r = read_requests(read_file(kSam + "/requests.yaml"), kSam + "/requests.yaml");
  return r;
}

// SAM's home, as the person names it.
SlotValues sam_values() {
  return {{"item", {{"migralgine", {"migralgine", "migraine tablets"}, {}, {}}, {"glass", {"glass", "glass of water"}, {}, {}},
                    {"book", {"book"}, {}, {}}}},
          {"scene", {{"table", {"table"}, {}, {}}, {"counter", {"counter"}, {}, {}}, {"shelf", {"shelf"}, {}, {}}}}};
}
const HomeValues kHome = {{"person", "pt5"}};

std::string goal(const std::string& request) { return understand(sam_requests(), request, sam_values(), kHome).goal; }

std::string error(const std::string& request) {
  try {
    understand(sam_requests(), request, sam_values(), kHome);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Requests, ReadEachKindOfRequest) {
  EXPECT_EQ(goal("bring migralgine to the person"), "(position migralgine pt5)");
  EXPECT_EQ(goal("Bring the Migraine Tablets to me."), "(position migralgine pt5)");
  EXPECT_EQ(goal("bring migralgine to my mouth"), "(person-holds migralgine)");
  EXPECT_EQ(goal("hand the glass to the person"), "(person-holds glass)");
  EXPECT_EQ(goal("give book to me"), "(person-holds book)");
  EXPECT_EQ(goal("put the glass on the shelf"), "(in-scene glass shelf)");
  EXPECT_EQ(goal("PUT glass of water IN counter"), "(in-scene glass counter)");
  Understood u = understand(sam_requests(), "  (and (position book pt5) (person-holds glass))  ", sam_values(), kHome);
  EXPECT_EQ(u.goal, "(and (position book pt5) (person-holds glass))");
  EXPECT_EQ(u.problem_name, "goal");
  EXPECT_EQ(u.by, nullptr);
  Understood b = understand(sam_requests(), "bring migralgine to the person", sam_values(), kHome);
  EXPECT_EQ(b.problem_name, "bring-migralgine-to-the-person");
  ASSERT_NE(b.by, nullptr);
  EXPECT_EQ(b.by->name, "bring");
  EXPECT_EQ(b.slots.at("item"), "migralgine");
}

TEST(Requests, ErrorsNameTheFieldAndTheKnownNames) {
  EXPECT_EQ(error("bring aspirin to me"), "goal:1:7: error: I do not know 'aspirin'. I know migralgine, glass and book.");
  EXPECT_EQ(error("put the book on the sofa"), "goal:1:21: error: I do not know 'sofa'. I know table, counter and shelf.");
  EXPECT_EQ(error("make coffee"),
            "goal:1:1: error: I cannot do 'make coffee'. I can: 'Bring it to me (to where I sit, put down beside me)', "
            "'Hand it to me (held out for me to take from its hand)', 'Put it on table, counter or shelf' or 'Stop and "
            "come to me'. Say, for example, 'bring migralgine to the person'.");
  EXPECT_EQ(goal("bring migralgine"), "(position migralgine pt5)");
  EXPECT_EQ(error("bring migralgine to the attic"), "goal:1:25: error: I do not know 'attic'. I know table, counter and shelf.");
  EXPECT_EQ(error("   "), "goal:1:1: error: the request is empty: say what to do, e.g. 'bring migralgine to the person'");
  EXPECT_EQ(error("(position migralgine pt5"), "goal:1:25: error: the PDDL goal is missing 1 ')'");
  EXPECT_EQ(error("(a)) (b)"), "goal:1:4: error: this ')' closes nothing");
  EXPECT_EQ(error("(a) b"), "goal:1:5: error: text after the end of the PDDL goal");
}

// The person's words of an object say it back; a name shared by several objects is asked back.
TEST(Requests, SaidBackInThePersonsWords) {
  SlotValues v = sam_values();
  v["item"][0].said = "the migraine tablets";
  v["scene"][0].said = "the kitchen table";
  v["scene"][0].aliases = {"kitchen"};
  v["scene"][1].aliases = {"kitchen"};
  Understood u = understand(sam_requests(), "put migralgine on the table", v, kHome);
  EXPECT_EQ(u.said, "Put the migraine tablets on the kitchen table");
  try {
    understand(sam_requests(), "put migralgine in the kitchen", v, kHome);
    ADD_FAILURE() << "a name of two scenes was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "goal:1:23: error: Did you mean 'put the migraine tablets on the kitchen table' or "
                                     "'put the migraine tablets on counter'?");
  }
}

TEST(Requests, ExamplesTakeEachObjectOfEachSlot) {
  std::vector<std::string> all = example_requests(sam_requests(), sam_values(), kHome);
  ASSERT_EQ(all.size(), 3u + 3u + 9u + 1u);  // bring, hand, put, and the urgent come (no slot)
  EXPECT_EQ(all.back(), "stop and come to me");
  EXPECT_EQ(all.front(), "bring migralgine to the person");
  EXPECT_EQ(all[3], "hand migralgine to the person");
  EXPECT_EQ(all[6], "put migralgine on table");
  EXPECT_EQ(all[all.size() - 2], "put book on shelf");
  // Each example reads back as the request it stands for.
  for (const std::string& r : all) EXPECT_EQ(error(r), "(no error)") << r;
  // The filter drops those whose goal it rejects (one that holds already).
  auto open = [](const std::string& g) { return g != "(in-scene book shelf)"; };
  std::vector<std::string> some = example_requests(sam_requests(), sam_values(), kHome, open);
  EXPECT_EQ(some.size(), all.size() - 1);
  EXPECT_EQ(std::count(some.begin(), some.end(), "put book on shelf"), 0);
}

std::string file_error(const std::string& text) {
  try {
    read_requests(text, "requests.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// `urgent: true` marks a request that preempts the running one (docs/robot-package.md); anything
// but a boolean is refused at its place.
TEST(Requests, UrgentIsReadAndABadValueIsRefusedAtItsPlace) {
  const std::string head = "slots:\n  item: item\nrequests:\n  - name: come\n    phrases: [come here]\n    goal: (clamp-open)\n";
  Requests r = read_requests(head + "    urgent: true\n", "requests.yaml");
  ASSERT_EQ(r.requests.size(), 1u);
  EXPECT_TRUE(r.requests[0].urgent);
  EXPECT_FALSE(read_requests(head, "requests.yaml").requests[0].urgent) << "not urgent unless said";
  std::string e = file_error(head + "    urgent: maybe\n");
  EXPECT_NE(e.find("requests.yaml:7:13"), std::string::npos) << e;
  EXPECT_NE(e.find("expected true or false"), std::string::npos) << e;
}

TEST(Requests, TheFileSaysWhereItIsWrong) {
  std::string text = R"(slots:
  item: item
requests:
  - name: bring
    phrases:
      - bring {item} to {place}
      - "{item} please"
      - take {item
    goal: (position {item} {where})
  - name: bring
    phrases:
      - fetch {item}
    goal: (holding {item})
    colour: red
)";
  std::string e = file_error(text);
  EXPECT_NE(e.find("requests.yaml:6:25: error: {place} is not a slot of the slots list"), std::string::npos) << e;
  EXPECT_NE(e.find("requests.yaml:7:9: error: a phrase starts with a word (the verb), not a slot"), std::string::npos) << e;
  EXPECT_NE(e.find("requests.yaml:8:14: error: an unclosed or empty '{' in the phrase"), std::string::npos) << e;
  EXPECT_NE(e.find("requests.yaml:9:28: error: {where} in the goal is filled by no phrase"), std::string::npos) << e;
  EXPECT_NE(e.find("requests.yaml:10:11: error: request 'bring' is given twice (the first at line 4)"), std::string::npos) << e;
  EXPECT_NE(e.find("requests.yaml:14:5: error: unknown key 'colour' in a request"), std::string::npos) << e;
  EXPECT_NE(file_error("requests: [").find("requests.yaml:1:12: error: YAML:"), std::string::npos) << file_error("requests: [");
  EXPECT_NE(file_error("- a\n- b\n").find("is a YAML mapping"), std::string::npos);
}

}  // namespace
