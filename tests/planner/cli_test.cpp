// The `midas plan` and `midas validate` commands as a user meets them: output, exit status,
// and error messages with the source line and a caret.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

#include "common/files.hpp"

namespace {

struct Outcome {
  int status;
  std::string out;  // stdout and stderr together
};

Outcome run(const std::string& args) {
  std::string cmd = std::string(MIDAS_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  int raw = pclose(pipe);
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

std::string temp_file(const std::string& name, const std::string& contents) {
  auto path = std::filesystem::temp_directory_path() / ("midas-cli-test-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << contents;
  return path.string();
}

const std::string kSam = "examples/sam/domain.pddl examples/sam/problem.pddl";

// A SAM problem with a 400-waypoint corridor, too long for blind search within a megabyte:
// "DOMAIN PROBLEM" arguments.
std::string long_corridor_problem() {
  std::string init = "(mobile-base w0 abm) (arm-pose ptrt rotrt) (not-clamp-open) (clamp-empty) (arm-transport ptrt rotrt)"
                     " (arm-drop ptrd rotrd) (approach-x-y-z it pto) (approach-rx-ry-rz it roto)"
                     " (approach-x-y-z sc pts) (approach-rx-ry-rz sc rots) (usr-selected-zone sc it) (position it w0)"
                     " (scene-at sc w0) (in-scene it sc)";
  std::string points;
  for (int i = 0; i < 400; ++i) {
    points += " w" + std::to_string(i);
    if (i > 0) init += " (path w" + std::to_string(i - 1) + " w" + std::to_string(i) + ") (path w" + std::to_string(i) +
                       " w" + std::to_string(i - 1) + ")";
  }
  return "examples/sam/domain.pddl " +
         temp_file("long.pddl", "(define (problem long) (:domain sam) (:objects" + points +
                                    " - point2D ptrt ptrd pto pts - point3D rotrt rotrd roto rots - rotation3D abm - angle"
                                    " sc - scene it - item) (:init " + init + ") (:goal (position it w399)))");
}

}  // namespace

TEST(PlanCommand, PrintsTheSeedsTableFormatAndStatistics) {
  Outcome r = run("plan " + kSam);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0: (arm-position-"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("13: (drop-object migralgine pt5 abm ptrd rotrd) [1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plan found: 14 actions, cost 14"), std::string::npos);
  EXPECT_NE(r.out.find("expanded"), std::string::npos);
  EXPECT_NE(r.out.find("peak memory"), std::string::npos);
}

TEST(PlanCommand, WritesIpcAndJsonFormats) {
  Outcome ipc = run("plan -q --format ipc " + kSam);
  EXPECT_EQ(ipc.status, 0);
  EXPECT_EQ(ipc.out.rfind("(arm-position-", 0), 0u) << ipc.out;
  EXPECT_NE(ipc.out.find("; cost = 14 (unit cost)"), std::string::npos) << ipc.out;
  Outcome json = run("plan -q --format json " + kSam);
  EXPECT_EQ(json.status, 0);
  EXPECT_NE(json.out.find("\"status\": \"plan found\""), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"cost\": 14"), std::string::npos);
}

TEST(PlanCommand, WritesTheOutputFileThatValidateAccepts) {
  std::string out = temp_file("plan.txt", "old contents");
  Outcome r = run("plan -q -o " + out + " " + kSam);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "");
  Outcome v = run("validate " + kSam + " " + out);
  EXPECT_EQ(v.status, 0);
  EXPECT_EQ(v.out, "plan valid: 14 actions, cost 14\n");
  std::filesystem::remove(out);
}

TEST(PlanCommand, ReportsSyntaxErrorsWithCaretAndStatus2) {
  std::string domain = temp_file("bad.pddl", "(define (domain d)\n  (:predicates (p)\n");
  Outcome r = run("plan " + domain + " examples/sam/problem.pddl");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(domain + ":2:3: error: unbalanced parenthesis"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  (:predicates (p)\n    ^"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0:"), std::string::npos);  // no plan printed
  std::filesystem::remove(domain);
}

TEST(PlanCommand, DistinguishesUnsolvableFromLimitReached) {
  std::string domain = temp_file("token.pddl",
                                 "(define (domain token) (:predicates (token) (left) (right))"
                                 " (:action l :precondition (token) :effect (and (not (token)) (left)))"
                                 " (:action r :precondition (token) :effect (and (not (token)) (right))))");
  std::string problem = temp_file("both.pddl", "(define (problem b) (:domain token) (:init (token)) (:goal (and (left) (right))))");
  Outcome r = run("plan " + domain + " " + problem);
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.out.find("proved unsolvable"), std::string::npos) << r.out;
  std::filesystem::remove(domain);
  std::filesystem::remove(problem);
  Outcome limited = run("plan --heuristic blind --navigation none --memory-limit 1 " + long_corridor_problem());
  EXPECT_EQ(limited.status, 4) << limited.out;
  EXPECT_NE(limited.out.find("memory limit reached"), std::string::npos) << limited.out;
  Outcome directory = run("plan examples " + kSam.substr(kSam.find(' ') + 1));
  EXPECT_EQ(directory.status, 2);
  EXPECT_NE(directory.out.find("examples: error: is a directory, not a file"), std::string::npos) << directory.out;
  Outcome missing = run("plan no-such-domain.pddl " + kSam.substr(kSam.find(' ') + 1));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("no-such-domain.pddl: error: cannot read file"), std::string::npos) << missing.out;
}

TEST(ValidateCommand, NamesTheFailingStepAndExitsWith1) {
  std::string plan = temp_file("short.txt", "0: (open-clamp) [1]\n1: (move-mobile-base pt1 pt2 ptr3 rotr3 abm) [1]\n");
  Outcome r = run("validate " + kSam + " " + plan);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("plan invalid: step 2 (move-mobile-base pt1 pt2 ptr3 rotr3 abm): precondition"), std::string::npos)
      << r.out;
  std::string garbage = temp_file("garbage.txt", "0: (open-clamp [1]\n");
  Outcome g = run("validate " + kSam + " " + garbage);
  EXPECT_EQ(g.status, 2);
  EXPECT_NE(g.out.find(garbage + ":1:"), std::string::npos) << g.out;
  std::filesystem::remove(plan);
  std::filesystem::remove(garbage);
}

TEST(Commands, HaveHelp) {
  for (const char* cmd : {"plan", "validate"}) {
    Outcome r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
  EXPECT_EQ(run("plan").status, 2);
}

// Exit status of `midas ARGS` with stdout sent to /dev/full; stderr into `err`.
int status_with_full_stdout(const std::string& args, std::string& err) {
  std::string log = temp_file("full-stderr.txt", "");
  int raw = std::system((std::string(MIDAS_BINARY) + " " + args + " >/dev/full 2>" + log).c_str());
  err = midas::read_file(log);
  std::filesystem::remove(log);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(PlanCommand, AFullDiskOnStdoutIsAFailure) {
  std::string err;
  EXPECT_EQ(status_with_full_stdout("plan -q " + kSam, err), 1);
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
  EXPECT_EQ(status_with_full_stdout("plan -q --format json " + kSam, err), 1);
  EXPECT_EQ(status_with_full_stdout("validate " + kSam + " examples/sam/plan-table2.txt", err), 1);
  EXPECT_NE(err.find("cannot write to standard output"), std::string::npos) << err;
}

TEST(PlanCommand, OutputThroughASymlinkKeepsTheLinkAndAFullDeviceFails) {
  std::string target = temp_file("linked-plan.txt", "old");
  auto link = std::filesystem::path(target).parent_path() / ("midas-cli-test-" + std::to_string(::getpid()) + "-link");
  std::filesystem::remove(link);
  std::filesystem::create_symlink(target, link);
  Outcome r = run("plan -q -o " + link.string() + " " + kSam);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_NE(midas::read_file(target).find("13: (drop-object migralgine pt5 abm ptrd rotrd) [1]"), std::string::npos);
  // A link to /dev/full: written through, so the plan is lost and the exit status says so.
  std::filesystem::remove(link);
  std::filesystem::create_symlink("/dev/full", link);
  Outcome full = run("plan -q -o " + link.string() + " " + kSam);
  EXPECT_EQ(full.status, 1) << full.out;
  EXPECT_NE(full.out.find("No space left on device"), std::string::npos) << full.out;
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
  std::filesystem::remove(link);
  std::filesystem::remove(target);
}

TEST(PlanCommand, SumsTheLargestCostsItAcceptsExactly) {
  std::string domain = temp_file("costly.pddl",
                                 "(define (domain costly) (:requirements :action-costs) (:predicates (p) (q))"
                                 " (:functions (total-cost))"
                                 " (:action a :effect (and (p) (increase (total-cost) 2147483647)))"
                                 " (:action b :precondition (p) :effect (and (q) (increase (total-cost) 2147483647))))");
  std::string problem = temp_file("costly-p.pddl", "(define (problem x) (:domain costly) (:init) (:goal (q))"
                                                  " (:metric minimize (total-cost)))");
  std::string plan = temp_file("costly-plan.txt", "");
  Outcome r = run("plan -o " + plan + " " + domain + " " + problem);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2 actions, cost 4294967294"), std::string::npos) << r.out;
  Outcome v = run("validate " + domain + " " + problem + " " + plan);
  EXPECT_EQ(v.out, "plan valid: 2 actions, cost 4294967294\n");
  std::string big = temp_file("costlier.pddl", "(define (domain costly) (:requirements :action-costs) (:predicates (p))"
                                               " (:functions (total-cost))"
                                               " (:action a :effect (and (p) (increase (total-cost) 4611686018427387904))))");
  Outcome refused = run("plan " + big + " " + problem);
  EXPECT_EQ(refused.status, 2) << refused.out;
  EXPECT_NE(refused.out.find(big + ":1:150: error: action cost 4611686018427387904 is too large"), std::string::npos)
      << refused.out;
  for (const auto& f : {domain, problem, plan, big}) std::filesystem::remove(f);
}

TEST(PlanCommand, RefusesDevicesAsInputInsteadOfReadingThemForEver) {
  Outcome zero = run("plan /dev/zero examples/sam/problem.pddl");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.out.find("/dev/zero: error: is a character device, not a file"), std::string::npos) << zero.out;
  Outcome problem = run("plan examples/sam/domain.pddl /dev/zero");
  EXPECT_EQ(problem.status, 2);
  Outcome plan = run("validate " + kSam + " /dev/zero");
  EXPECT_EQ(plan.status, 2);
  EXPECT_NE(plan.out.find("/dev/zero: error: is a character device, not a file"), std::string::npos) << plan.out;
}

TEST(PlanCommand, AGoalThatAlreadyHoldsIsTheEmptyPlanAndExits0) {
  std::string problem = midas::read_file("examples/sam/problem.pddl");
  std::string goal = "(:goal (position migralgine pt5))";
  problem.replace(problem.find(goal), goal.size(), "(:goal (and (position migralgine pt2) (mobile-base pt1 abm)))");
  std::string file = temp_file("done.pddl", problem);
  std::string plan = temp_file("done-plan.txt", "old plan");
  Outcome r = run("plan -o " + plan + " examples/sam/domain.pddl " + file);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("midas plan: plan found: 0 actions, cost 0 (the goal already holds: nothing to do)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(midas::read_file(plan), "");
  Outcome v = run("validate examples/sam/domain.pddl " + file + " " + plan);
  EXPECT_EQ(v.status, 0) << v.out;
  EXPECT_EQ(v.out, "plan valid: 0 actions, cost 0\n");
  Outcome json = run("plan -q --format json examples/sam/domain.pddl " + file);
  EXPECT_EQ(json.status, 0);
  EXPECT_NE(json.out.find("\"goal_already_holds\": true"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"plan\": []"), std::string::npos) << json.out;
  std::filesystem::remove(file);
  std::filesystem::remove(plan);
}
