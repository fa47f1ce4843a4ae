// A hundred ways a person asks (issue 19.2), read against the real packages (examples/sam,
// examples/caddy): each accepted phrasing with the goal it gives, each refused one with the gist
// of what the person is told. The language (polite forms, synonyms, plurals, names) is the
// packages' requests.yaml; nothing here knows it.
#include <gtest/gtest.h>

#include "package/robot_package.hpp"

namespace {

using namespace midas;
using namespace midas::package;

struct Reader {
  RobotPackage pkg;
  SlotValues values;
  HomeValues home;
  explicit Reader(const std::string& name)
      : pkg(load_robot_package(std::string(MIDAS_SOURCE_DIR) + "/examples/" + name)),
        values(slot_values(pkg, home_problem(pkg, "(and)"))),
        home(home_values(pkg)) {}
};

const Reader& sam() {
  static const Reader r("sam");
  return r;
}
const Reader& caddy() {
  static const Reader r("caddy");
  return r;
}

// One phrasing: the goal it means, or (goal empty) the words the refusal must carry.
struct Case {
  const char* request;
  const char* goal;
  const char* refusal;
};

// What the reader answers: "goal: ..." or "refused: ...".
std::string answer(const Reader& r, const std::string& request) {
  try {
    return "goal: " + understand(r.pkg.requests, request, r.values, r.home).goal;
  } catch (const InputError& e) {
    return std::string("refused: ") + e.what();
  }
}

void check(const Reader& r, const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    const std::string got = answer(r, c.request);
    if (*c.goal) {
      EXPECT_EQ(got, std::string("goal: ") + c.goal) << "request: " << c.request;
    } else {
      EXPECT_EQ(got.rfind("refused: ", 0), 0u) << "request: " << c.request << "\n" << got;
      EXPECT_NE(got.find(c.refusal), std::string::npos) << "request: " << c.request << "\n" << got;
    }
  }
}

const char* const kBringTablets = "(position migralgine pt5)";
const char* const kBringBook = "(position book pt5)";
const char* const kBringGlass = "(position glass pt5)";
const char* const kHandTablets = "(person-holds migralgine)";
const char* const kHandGlass = "(person-holds glass)";
const char* const kHandBook = "(person-holds book)";

TEST(Phrasing, SamUnderstandsWhatPeopleSay) {
  check(sam(), {
      // The package's own phrases and the README's examples.
      {"bring migralgine to the person", kBringTablets, ""},
      {"bring me the migralgine", kBringTablets, ""},
      {"bring migralgine to me", kBringTablets, ""},
      {"BRING MIGRALGINE TO THE PERSON", kBringTablets, ""},
      {"  bring   migralgine  ", kBringTablets, ""},
      {"bring migralgine to the person.", kBringTablets, ""},
      // Articles, "me", "my", polite forms, punctuation.
      {"fetch the book", kBringBook, ""},
      {"could you please bring me my migraine tablets", kBringTablets, ""},
      {"Bring the migraine tablets to me, please.", kBringTablets, ""},
      {"Bring me the migraine tablets!", kBringTablets, ""},
      {"please fetch me the book", kBringBook, ""},
      {"can you get me the glass of water please", kBringGlass, ""},
      {"could you bring me the book?", kBringBook, ""},
      {"would you mind bringing me the book", kBringBook, ""},
      {"robot, bring me my book", kBringBook, ""},
      {"sam, fetch my tablets please", kBringTablets, ""},
      {"grab the book for me", kBringBook, ""},
      {"bring me the migralgine now", kBringTablets, ""},
      {"bring me the book right away, thank you", kBringBook, ""},
      {"hey robot, could you please get me some water", kBringGlass, ""},
      {"would you be so kind as to bring me the book", kBringBook, ""},
      {"I need you to bring me the glass of water", kBringGlass, ""},
      // Wishes said as such.
      {"I need my migraine tablets", kBringTablets, ""},
      {"i want the book", kBringBook, ""},
      {"I'd like a glass of water, please", kBringGlass, ""},
      {"can I have my pills?", kBringTablets, ""},
      {"may I have the book", kBringBook, ""},
      // Plurals, singulars, hyphens and the package's other names.
      {"bring me the migraine tablet", kBringTablets, ""},
      {"bring me the books", kBringBook, ""},
      {"bring the migraine-tablets", kBringTablets, ""},
      {"bring me a glass of water", kBringGlass, ""},
      {"get me a drink", kBringGlass, ""},
      {"fetch my medicine", kBringTablets, ""},
      {"bring me the painkillers", kBringTablets, ""},
      {"bring the novel to me", kBringBook, ""},
      {"carry the book to me", kBringBook, ""},
      {"take the book to me", kBringBook, ""},
      {"bring the book to mrs martin", kBringBook, ""},
      {"bring the book here", kBringBook, ""},
      // Hand it over: into the person's hand.
      {"hand me the glass", kHandGlass, ""},
      {"give me the glass of water", kHandGlass, ""},
      {"pass me the book", kHandBook, ""},
      {"hand the glass to the person", kHandGlass, ""},
      {"give the book to me", kHandBook, ""},
      {"hand over the book", kHandBook, ""},
      {"hand the tablets to me", kHandTablets, ""},
      {"bring the migraine tablets to my mouth", kHandTablets, ""},
      {"bring the glass to my hand", kHandGlass, ""},
      {"please give me my pills", kHandTablets, ""},
      {"could you pass me the water, please", kHandGlass, ""},
      // Put it somewhere: the furniture by its name, its words or its room.
      {"put the glass on the shelf", "(in-scene glass shelf)", ""},
      {"put migralgine on table", "(in-scene migralgine table)", ""},
      {"place the book on the kitchen table", "(in-scene book table)", ""},
      {"put the book in the bedroom", "(in-scene book shelf)", ""},
      {"put the glasses on the counter", "(in-scene glass counter)", ""},
      {"put the book onto the shelf", "(in-scene book shelf)", ""},
      {"set the glass down on the counter", "(in-scene glass counter)", ""},
      {"put the glass on the bedroom shelf", "(in-scene glass shelf)", ""},
      {"take the book to the shelf", "(in-scene book shelf)", ""},
      {"carry the glass to the table", "(in-scene glass table)", ""},
      {"leave the glass on the counter", "(in-scene glass counter)", ""},
      {"bring the book back to the shelf", "(in-scene book shelf)", ""},
      {"put the book away on the shelf", "(in-scene book shelf)", ""},
      {"bring the book to the kitchen table", "(in-scene book table)", ""},
      {"move the tablets to the kitchen counter", "(in-scene migralgine counter)", ""},
      {"bring the book to the bedroom", "(in-scene book shelf)", ""},
      {"could you put my book back on the shelf, please", "(in-scene book shelf)", ""},
      {"PUT glass of water IN counter", "(in-scene glass counter)", ""},
      // A PDDL goal passes as it is.
      {"(position book pt5)", "(position book pt5)", ""},

      // Small typos: asked back, never guessed.
      {"brnig the book", "", "Did you mean 'bring the book'?"},
      {"brin me the book", "", "Did you mean 'bring me the book'?"},
      {"bring me the bok", "", "Did you mean 'bring me the book'?"},
      {"bring the boook", "", "Did you mean 'bring the book'?"},
      {"bring the migralgin", "", "Did you mean 'bring the migraine tablets'?"},
      {"bring me the migrane tablets", "", "Did you mean 'bring me the migraine tablets'?"},
      {"bring the glass of watr", "", "Did you mean 'bring the glass of water'?"},
      {"put the book on the tabel", "", "Did you mean 'put the book on the kitchen table'?"},
      // A name of several things: which one.
      {"bring migralgine to the kitchen", "",
       "Did you mean 'put the migraine tablets on the kitchen counter' or 'put the migraine tablets on the kitchen "
       "table'?"},
      {"put the book in the kitchen", "", "or 'put the book on the kitchen table'?"},
      // Unknown things: named, with what the robot knows instead.
      {"bring aspirin", "", "I do not know 'aspirin'. I know the book, the glass of water and the migraine tablets."},
      {"bring aspirin to me", "", "I do not know 'aspirin'."},
      {"fetch the aspirin", "", "I do not know 'aspirin'."},
      {"bring the book to the attic", "", "I do not know 'attic'. I know the kitchen counter, the bedroom shelf and the kitchen table."},
      {"bring migralgine to the bathroom", "", "I do not know 'bathroom'."},
      {"put the book on the sofa", "", "I do not know 'sofa'. I know the kitchen counter"},
      {"bring the book to the living room", "", "I do not know 'living room'."},
      {"give it to me", "", "I do not know 'it'."},
      {"bring me the remote control", "", "I do not know 'remote control'."},
      // What it cannot do: what it can do instead.
      {"make coffee", "", "I cannot do 'make coffee'. I can: 'Bring it to me"},
      {"open the door", "", "I cannot do 'open the door'."},
      {"dance", "", "Say, for example, 'bring the book to the person'."},
      {"put the book back", "", "'Put it on the kitchen counter, the bedroom shelf or the kitchen table'"},
      {"bring", "", "I cannot do 'bring'."},
      {"please", "", "I cannot do 'please'."},
      {"thank you", "", "I cannot do 'thank you'."},
      {"", "", "the request is empty"},
      {"(position book pt5", "", "the PDDL goal is missing 1 ')'"},
  });
}

TEST(Phrasing, CaddyUnderstandsWhatPeopleSay) {
  const char* const kTea = "(and (told-ready kettle) (presented cup worktop))";
  check(caddy(), {
      {"help me make tea", kTea, ""},
      {"make tea", kTea, ""},
      {"could you make me a cup of tea, please", kTea, ""},
      {"brew a cup of tea", kTea, ""},
      {"I would like a cup of tea", kTea, ""},
      {"tea, please", kTea, ""},
      {"take the cup to the worktop", "(presented cup worktop)", ""},
      {"bring my mug to the kitchen worktop", "(presented cup worktop)", ""},
      {"carry the plate to the dining table", "(presented plate dining-table)", ""},
      {"bring the plates to the dining table", "(presented plate dining-table)", ""},
      {"take the plate to the kitchen", "(presented plate worktop)", ""},
      {"switch on the kettle", "(told-ready kettle)", ""},
      {"switch the kettle on", "(told-ready kettle)", ""},
      {"turn on the kettle", "(told-ready kettle)", ""},
      {"boil the kettle", "(told-ready kettle)", ""},
      {"heat up the water", "(told-ready kettle)", ""},
      {"open the kitchen door", "(door-open kitchen-door)", ""},
      {"please open the door", "(door-open kitchen-door)", ""},
      {"swich on the kettle", "", "Did you mean 'switch on the kettle'?"},
      {"take the cup to the garden", "", "I do not know 'garden'."},
      {"bring me the newspaper", "", "I cannot do 'bring me the newspaper'."},
      {"make coffee", "", "I cannot do 'make coffee'."},
  });
}

// Every request `midas robot examples` prints reads back as the goal it was made from.
TEST(Phrasing, EveryOfferedRequestReadsBack) {
  for (const Reader* r : {&sam(), &caddy()}) {
    std::vector<Offer> all = offers(r->pkg.requests, r->values, r->home);
    ASSERT_FALSE(all.empty());
    for (const Offer& o : all) {
      EXPECT_EQ(answer(*r, o.request), "goal: " + o.goal) << o.request;
    }
  }
}

}  // namespace
