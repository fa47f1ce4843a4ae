// `midas run` as a user runs it: the replanning flags take effect, bad values are refused with the
// flag named, and every replan is told as it happens, the one that finds no plan too.
#include <gtest/gtest.h>

#include <string>

#include "../support/cli_test.hpp"
#include "../support/sam_copy.hpp"

namespace {

using midas::testing::CliResult;
using midas::testing::SamCopy;
class RunCli : public midas::testing::CliTest {};

const std::string kBring = " --goal 'bring migralgine to the person'";
// Closed from the start, the arm cannot open it, its sensor says so: the robot stops at pt1.
const std::string kSensedLockedKitchen = "open: true, openable: false, sensor: true";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The summary's "simulated 305.0 s"; -1 when there is none.
double simulated_seconds(const std::string& out) {
  std::size_t at = out.find("summary: ");
  at = at == std::string::npos ? at : out.find(", simulated ", at);
  return at == std::string::npos ? -1 : std::stod(out.substr(at + 12));
}

TEST_F(RunCli, DoorWaitZeroStopsAtOnceWhereTheDefaultWaits) {
  SamCopy sam("kitchen-door", kSensedLockedKitchen);
  const std::string args = "run " + sam.dir() + kBring + " --fault door-closed=kitchen-door";
  CliResult waited = midas(args);
  EXPECT_EQ(waited.status, 3) << waited.err;  // no plan exists
  EXPECT_TRUE(contains(waited.out, "waiting up to 300 s for the kitchen-door to be reported open")) << waited.out;
  EXPECT_TRUE(contains(waited.out, "display: I am waiting for the kitchen door to be opened")) << waited.out;
  EXPECT_GE(simulated_seconds(waited.out), 300.0) << waited.out;

  CliResult stopped = midas(args + " --door-wait 0");
  EXPECT_EQ(stopped.status, 3) << stopped.err;
  EXPECT_FALSE(contains(stopped.out, "I am waiting")) << stopped.out;
  EXPECT_TRUE(contains(stopped.out, "found no plan: the kitchen door is closed and I cannot open it; the mission ends"))
      << stopped.out;
  double t = simulated_seconds(stopped.out);
  EXPECT_GE(t, 0.0) << stopped.out;
  EXPECT_LT(t, 30.0) << stopped.out;

  CliResult short_wait = midas(args + " --door-wait 20");
  EXPECT_TRUE(contains(short_wait.out, "waiting up to 20 s for the kitchen-door")) << short_wait.out;
  EXPECT_NEAR(simulated_seconds(short_wait.out), t + 20, 1.0) << short_wait.out;
}

// The living-door (slow to open, with a sensor) closes at 40 s and opens again at 50 s, when the
// way back through it is a few seconds shorter than the detour: by default (10 s) no turn back;
// with --reopen-saving 0 the robot turns back.
TEST_F(RunCli, ReopenSavingDecidesWhetherADoorReportedOpenTurnsTheRobotBack) {
  SamCopy sam("living-door", "open: true, sensor: true, opening_time: 600");
  const std::string args =
      "run " + sam.dir() + kBring + " --fault door-closed=living-door@40 --fault door-opened=living-door@50";
  CliResult kept = midas(args);
  EXPECT_EQ(kept.status, 0) << kept.err;
  EXPECT_TRUE(contains(kept.out, "replanning (1/3): the living-door was reported closed\n")) << kept.out;
  EXPECT_FALSE(contains(kept.out, "replanning (2/3)")) << kept.out;

  CliResult back = midas(args + " --reopen-saving 0");
  EXPECT_EQ(back.status, 0) << back.err;
  EXPECT_TRUE(contains(back.out, "replanning (2/3): the living-door was reported open: a plan ")) << back.out;
}

TEST_F(RunCli, NegativeWaitsAndSavingsAreRefusedNamingTheFlag) {
  CliResult wait = midas("run examples/sam" + kBring + " --door-wait -1");
  EXPECT_EQ(wait.status, 2);
  EXPECT_TRUE(contains(wait.err, "--door-wait: error: must be 0 or more seconds")) << wait.err;
  EXPECT_EQ(wait.out, "");  // refused before the mission starts
  CliResult saving = midas("run examples/sam" + kBring + " --reopen-saving -5");
  EXPECT_EQ(saving.status, 2);
  EXPECT_TRUE(contains(saving.err, "--reopen-saving: error: must be 0 or more seconds")) << saving.err;
  EXPECT_EQ(saving.out, "");
}

TEST_F(RunCli, AMissionLimitPastAYearIsRefusedRatherThanOverflowed) {
  for (const char* minutes : {"inf", "1e300", "0"}) {
    CliResult r = midas("run examples/sam" + kBring + " --max-minutes " + minutes);
    EXPECT_EQ(r.status, 2) << minutes;
    EXPECT_TRUE(contains(r.err, "--max-minutes: error: must be a positive number of minutes")) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

// The kitchen door closed, the arm cannot open it and it has no sensor: the replan finds no plan,
// and the person reads so at once, with why the mission ends, under the attempt's line.
TEST_F(RunCli, AReplanThatFindsNoPlanIsToldWithWhyTheMissionEnds) {
  SamCopy sam("kitchen-door", "open: true, openable: false");
  CliResult r = midas("run " + sam.dir() + kBring + " --fault door-closed=kitchen-door");
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(contains(r.out,
                       "replanning (1/3): the kitchen-door is closed\n"
                       "replan 1 found no plan: the kitchen door is closed and I cannot open it; the mission ends\n"))
      << r.out;
  // Quiet: the outcome and the summary only.
  CliResult quiet = midas("run " + sam.dir() + kBring + " --fault door-closed=kitchen-door -q");
  EXPECT_FALSE(contains(quiet.out, "replanning")) << quiet.out;
}

// --requests: the page's queue on the command line (docs/commands.md).
TEST_F(RunCli, ARequestsFileIsAQueueWithTheSameMergeRules) {
  CliResult r = midas("run examples/sam --requests " +
                      file("requests.txt", "# while it fetches the tablets\nbring migralgine to me\n\nput glass on table\n"
                                           "bring book to me\n"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "request 2 taken on the same trip: a plan of ")) << r.out;
  EXPECT_TRUE(contains(r.out, "next request 3: bring book to me")) << r.out;
  EXPECT_TRUE(contains(r.out, "goal reached: (position book pt5)")) << r.out;
}

TEST_F(RunCli, RequestsFromStdinAndAnUrgentOneAtItsTime) {
  CliResult r = midas("run examples/sam --goal 'bring migralgine to me' --requests - < " +
                      file("urgent.txt", "@50 stop and come to me\n"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "urgent request 2 given: stop and come to me")) << r.out;
  EXPECT_TRUE(contains(r.out, "cause: set aside for an urgent request")) << r.out;
  EXPECT_TRUE(contains(r.out, "next request 1: bring migralgine to me")) << r.out;
  EXPECT_TRUE(contains(r.out, "goal reached: (position migralgine pt5)")) << r.out;
}

TEST_F(RunCli, ABadRequestsFileIsRefusedAtItsLineBeforeTheRobotMoves) {
  std::string path = file("bad.txt", "bring migralgine to me\nbring unicorn to me\n");
  CliResult r = midas("run examples/sam --requests " + path);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, path + ":2:1")) << r.err;
  EXPECT_TRUE(contains(r.err, "unicorn")) << r.err;
  EXPECT_FALSE(contains(r.out, "plan:")) << "nothing planned";
  CliResult time = midas("run examples/sam --requests " + file("time.txt", "@soon bring book to me\n"));
  EXPECT_EQ(time.status, 2);
  EXPECT_TRUE(contains(time.err, "time.txt:1:2")) << time.err;
  EXPECT_TRUE(contains(time.err, "expected @SECONDS")) << time.err;
  CliResult none = midas("run examples/sam");
  EXPECT_EQ(none.status, 2);
  EXPECT_TRUE(contains(none.err, "give a goal (--goal) or a requests file")) << none.err;
  CliResult empty = midas("run examples/sam --requests " + file("empty.txt", "# nothing\n"));
  EXPECT_EQ(empty.status, 2);
  EXPECT_TRUE(contains(empty.err, "no request in the requests file")) << empty.err;
}

}  // namespace
