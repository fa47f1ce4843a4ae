// The options whose values name a registry's entry (--heuristic, --format) as a user meets them:
// --help lists every registered entry with its help, an unknown name is refused listing the known
// ones, and every registered entry works. The tests walk the registries, so a new entry is
// covered by its registration alone.
#include <gtest/gtest.h>

#include "../support/cli_test.hpp"
#include "common/files.hpp"
#include "planner/heuristic.hpp"
#include "scenario/formats.hpp"
#include "scenario/isen_xml.hpp"

namespace {

using midas::planner::heuristics;
using midas::scenario::scenario_formats;
using Result = midas::testing::CliResult;
class RegistryOptions : public midas::testing::CliTest {};

const std::string kSam = "examples/sam/domain.pddl examples/sam/problem.pddl";
const std::string kPlan = "examples/sam/plan-table2.txt";
const std::string kLibrary = "examples/sam/handlers.yaml";
const std::string kScenario = "examples/sam/table3.xml";

TEST_F(RegistryOptions, HelpListsEveryHeuristicWithItsHelpAndTheDefault) {
  for (const std::string command : {"plan", "run"}) {
    Result r = midas(command + " --help");
    ASSERT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_NE(r.out.find("--heuristic TEXT:{lmcut,hmax,blind}"), std::string::npos) << r.out;
    for (const auto& h : heuristics().entries()) {
      std::string line = h.name + (h.name == "lmcut" ? " (default): " : ": ") + h.help;
      EXPECT_NE(r.out.find(line), std::string::npos) << command << " --help lacks: " << line;
    }
  }
}

TEST_F(RegistryOptions, AnUnknownHeuristicIsRefusedListingTheKnownOnes) {
  for (const std::string& command :
       std::vector<std::string>{"plan " + kSam, "run examples/sam --goal 'bring migralgine to the person'"}) {
    Result r = midas(command + " --heuristic ff");
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_NE(r.err.find("--heuristic: unknown heuristic 'ff'; known: lmcut, hmax, blind"), std::string::npos)
        << command << ": " << r.err;
    EXPECT_EQ(r.out, "") << command;
  }
}

TEST_F(RegistryOptions, EveryHeuristicFindsTheOptimalPlan) {
  for (const auto& h : heuristics().entries()) {
    Result r = midas("plan " + kSam + " --heuristic " + h.name + " --format ipc");
    EXPECT_EQ(r.status, 0) << h.name << ": " << r.err;
    EXPECT_NE(r.out.find("; cost = 14 (unit cost)"), std::string::npos) << h.name << ": " << r.out;
    EXPECT_NE(r.err.find("  " + h.name + ": initial h "), std::string::npos) << h.name << ": " << r.err;
  }
}

TEST_F(RegistryOptions, HelpListsEveryScenarioFormatWithItsHelpAndTheDefault) {
  struct Command {
    std::string help, default_format;
  };
  for (const Command& c : {Command{"translate --help", "isen"}, Command{"scenario convert --help", "dot"}}) {
    Result r = midas(c.help);
    ASSERT_EQ(r.status, 0) << c.help << ": " << r.err;
    EXPECT_NE(r.out.find("--format TEXT:{isen,dot,scxml}"), std::string::npos) << r.out;
    for (const auto& f : scenario_formats().entries()) {
      std::string line = f.name + (f.name == c.default_format ? " (default): " : ": ") + f.help;
      EXPECT_NE(r.out.find(line), std::string::npos) << c.help << " lacks: " << line;
    }
  }
}

TEST_F(RegistryOptions, AnUnknownScenarioFormatIsRefusedListingTheKnownOnes) {
  std::string out = file("out.png");
  for (const std::string& command :
       std::vector<std::string>{"translate " + kPlan + " " + kLibrary, "scenario convert " + kScenario}) {
    Result r = midas(command + " --format png -o " + out);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_NE(r.err.find("--format: unknown scenario format 'png'; known: isen, dot, scxml"), std::string::npos)
        << command << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
}

TEST_F(RegistryOptions, EveryScenarioFormatIsWrittenByItsRegisteredWriter) {
  std::string text = midas::read_file(std::string(MIDAS_SOURCE_DIR) + "/" + kScenario);
  midas::scenario::Scenario table3 = midas::scenario::read_isen_xml(text, kScenario);
  for (const auto& f : scenario_formats().entries()) {
    Result r = midas("scenario convert " + kScenario + " --format " + f.name);
    EXPECT_EQ(r.status, 0) << f.name << ": " << r.err;
    EXPECT_EQ(r.out, f.write(table3)) << f.name;
    Result t = midas("translate " + kPlan + " " + kLibrary + " --format " + f.name);
    EXPECT_EQ(t.status, 0) << f.name << ": " << t.err;
    EXPECT_FALSE(t.out.empty()) << f.name;
  }
}

}  // namespace
