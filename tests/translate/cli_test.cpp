// `midas translate` and `midas scenario` as a user runs them: exit statuses, outputs, and that
// nothing is written when the input is refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "common/files.hpp"
#include "../support/cli_test.hpp"

namespace {

namespace fs = std::filesystem;

using Result = midas::testing::CliResult;
class Cli : public midas::testing::CliTest {};

const std::string kPlan = "examples/sam/plan-table2.txt";
const std::string kLibrary = "examples/sam/handlers.yaml";

TEST_F(Cli, TranslateWritesTheGoldenScenario) {
  Result r = midas("translate " + kPlan + " " + kLibrary);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, midas::read_file(std::string(MIDAS_SOURCE_DIR) + "/tests/data/sam-table2-scenario.xml"));
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, TranslateToAFileInEachFormat) {
  std::string out = file("sam.xml");
  EXPECT_EQ(midas("translate " + kPlan + " " + kLibrary + " -o " + out).status, 0);
  EXPECT_NE(midas::read_file(out).find("<Model_Xml"), std::string::npos);
  Result dot = midas("translate " + kPlan + " " + kLibrary + " --format dot");
  EXPECT_EQ(dot.status, 0);
  EXPECT_EQ(dot.out.rfind("digraph \"sam scenario\" {", 0), 0u);
  Result scxml = midas("translate " + kPlan + " " + kLibrary + " --format scxml");
  EXPECT_EQ(scxml.status, 0);
  EXPECT_NE(scxml.out.find("<scxml xmlns=\"http://www.w3.org/2005/07/scxml\""), std::string::npos);
}

TEST_F(Cli, GraphvizRendersTheDotView) {
  // The view is meant for `dot`: Graphviz itself must accept it (scripts/setup installs it).
  std::string gv = file("sam.dot");
  ASSERT_EQ(midas("translate " + kPlan + " " + kLibrary + " --format dot -o " + gv).status, 0);
  std::string svg = file("sam.svg");
  int raw = std::system(("dot -Tsvg " + gv + " -o " + svg + " 2>" + file("dot.err")).c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << "dot refused the view: " << midas::read_file(file("dot.err"));
  std::string picture = midas::read_file(svg);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("AllStates"), std::string::npos);
  EXPECT_NE(picture.find("drop&#45;object migralgine pt5 abm ptrd rotrd"), std::string::npos);  // SVG escapes '-'
}

TEST_F(Cli, TranslateReadsEveryPlanFormat) {
  std::string ipc = file("plan.ipc", "(arm-position-for-transportation ptr3 rotr3 ptrt rotrt)\n(open-clamp)\n; cost = 2\n");
  std::string json = file("plan.json", R"({"plan": [{"action": "open-clamp", "args": []}]})");
  Result a = midas("translate " + ipc + " " + kLibrary);
  EXPECT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.out.find("<state name=\"open-clamp\" type=\"NORMAL_STATE\""), std::string::npos);
  Result b = midas("translate " + json + " " + kLibrary);
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_NE(b.out.find("<state name=\"open-clamp\" type=\"INITIAL_STATE\""), std::string::npos);
}

TEST_F(Cli, MissingOperatorsAreListedAndNothingIsWritten) {
  std::string plan = file("plan.txt", "0: (open-clamp) [1]\n1: (pour-water glass) [1]\n2: (wave) [1]\n3: (wave) [1]\n");
  std::string out = file("out.xml");
  Result r = midas("translate " + plan + " " + kLibrary + " -o " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(plan + ": error: operator 'pour-water' (used by step 1) has no handlers in " + kLibrary),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("operator 'wave' (used by steps 2, 3)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, APreviousOutputIsLeftUntouchedOnError) {
  std::string out = file("out.xml", "previous\n");
  std::string plan = file("plan.txt", "(no-such-operator)\n");
  EXPECT_EQ(midas("translate " + plan + " " + kLibrary + " -o " + out).status, 2);
  EXPECT_EQ(midas::read_file(out), "previous\n");
}

TEST_F(Cli, InputErrorsShowTheLineAndCaret) {
  std::string lib = file("lib.yaml", "operators:\n  open-clamp:\n    on_entry:\n      - Open(a=)\n    completion_event: E\n");
  Result r = midas("translate " + kPlan + " " + lib);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(lib + ":4:16: error: expected a value for the argument a"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("      - Open(a=)\n" + std::string(17, ' ') + "^"), std::string::npos) << r.err;
  Result bad_plan = midas("translate " + file("p.txt", "(open-clamp\n") + " " + kLibrary);
  EXPECT_EQ(bad_plan.status, 2);
  EXPECT_NE(bad_plan.err.find("p.txt:1:"), std::string::npos) << bad_plan.err;
}

TEST_F(Cli, BadCommandLines) {
  EXPECT_EQ(midas("translate " + kPlan).status, 2);
  EXPECT_EQ(midas("translate " + kPlan + " " + kLibrary + " --format png").status, 2);
  Result missing = midas("translate no-such-plan.txt " + kLibrary);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no-such-plan.txt"), std::string::npos);
}

TEST_F(Cli, ScenarioCheckAndConvert) {
  Result ok = midas("scenario check examples/sam/table3.xml");
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.out, "examples/sam/table3.xml: ok: 6 constants and variables, 1 sequence, 6 states, 1 agent\n");
  std::string bad = file("bad.xml", "<Model_Xml><IsenPropertiesSet>\n<sequence name=\"s\">\n<state name=\"x\"/>\n"
                                    "</sequence>\n</IsenPropertiesSet></Model_Xml>\n");
  Result r = midas("scenario check " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(bad + ":2:1: error: sequence 's' has no initial state"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad + ":1:12: error: the scenario has no <agent>"), std::string::npos) << r.err;
  Result dot = midas("scenario convert examples/sam/table3.xml");
  EXPECT_EQ(dot.status, 0);
  EXPECT_EQ(dot.out.rfind("digraph", 0), 0u);
  Result isen = midas("scenario convert examples/sam/table3.xml --format isen");
  EXPECT_EQ(isen.status, 0);
  EXPECT_NE(isen.out.find("<agent name=\"Automate1\""), std::string::npos);
  EXPECT_EQ(midas("scenario").status, 2);
}

}  // namespace
