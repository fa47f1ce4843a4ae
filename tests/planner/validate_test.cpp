#include <gtest/gtest.h>

#include "common/files.hpp"
#include "plan/plan_io.hpp"
#include "planner/validate.hpp"
#include "tasks.hpp"

using namespace midas;
using namespace midas::planner;

namespace {

plan::Plan table2() {
  std::string file = std::string(MIDAS_SOURCE_DIR) + "/examples/sam/plan-table2.txt";
  return plan::read_plan(read_file(file), file);
}

}  // namespace

TEST(Validator, AcceptsTheSeedsTable2Plan) {
  auto p = fixtures::sam();
  Validation v = validate(p.domain, p.problem, table2());
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(v.cost, 14);
}

TEST(Validator, NamesTheFirstStepWhosePreconditionFails) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  std::swap(plan.steps[0], plan.steps[1]);  // drive before the arm is in its transport pose
  Validation v = validate(p.domain, p.problem, plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 0);
  EXPECT_EQ(v.message, "step 1 (move-mobile-base pt1 pt2 ptrt rotrt abm): precondition (arm-pose ptrt rotrt) does not hold");
}

TEST(Validator, ReportsAGoalNotReached) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  plan.steps.pop_back();
  Validation v = validate(p.domain, p.problem, plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, -1);
  EXPECT_NE(v.message.find("(position migralgine pt5) does not hold"), std::string::npos) << v.message;
}

TEST(Validator, RefusesUnknownActionsArityAndObjects) {
  auto p = fixtures::sam();
  auto with_first = [&](plan::PlanStep step) {
    plan::Plan plan = table2();
    plan.steps[0] = std::move(step);
    return validate(p.domain, p.problem, plan);
  };
  Validation unknown = with_first({"fly", {"pt1"}});
  EXPECT_NE(unknown.message.find("unknown action 'fly'"), std::string::npos) << unknown.message;
  Validation arity = with_first({"open-clamp", {"pt1"}});
  EXPECT_NE(arity.message.find("takes 0 argument(s), 1 given"), std::string::npos) << arity.message;
  Validation object = with_first({"arm-position-for-transportation", {"ptr3", "rotr3", "ptrt", "nowhere"}});
  EXPECT_NE(object.message.find("unknown object 'nowhere'"), std::string::npos) << object.message;
  Validation type = with_first({"arm-position-for-transportation", {"pt1", "rotr3", "ptrt", "rotrt"}});
  EXPECT_NE(type.message.find("does not have the type of parameter ?pt1"), std::string::npos) << type.message;
  for (const auto* v : {&unknown, &arity, &object, &type}) {
    EXPECT_FALSE(v->valid);
    EXPECT_EQ(v->failed_step, 0);
  }
}

TEST(Validator, CountsActionCostsUnderTheMetric) {
  auto p = fixtures::parse_pair(fixtures::kRoadsDomain, fixtures::kRoadsProblem);
  Validation v = validate(p.domain, p.problem, plan::read_plan("(drive a b)\n", "plan"));
  EXPECT_TRUE(v.valid);
  EXPECT_EQ(v.cost, 10);
}

// PlanProgress: a plan followed step by step while it is carried out, with observations.
TEST(PlanProgress, FollowsTheSeedsPlanToItsGoal) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  PlanProgress progress(p.domain, p.problem, plan);
  EXPECT_EQ(progress.first_blocked(0), std::make_pair(-1, std::string()));
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    EXPECT_EQ(progress.check(k), "") << "step " << k + 1;
    progress.apply(k);
  }
  EXPECT_EQ(progress.cost(), 14);
  EXPECT_TRUE(progress.holds("(position migralgine pt5)"));
  EXPECT_EQ(progress.first_blocked(plan.steps.size()), std::make_pair(-1, std::string()));
}

TEST(PlanProgress, AnObservationThatBreaksALaterStepIsFoundAhead) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  PlanProgress progress(p.domain, p.problem, plan);
  progress.apply(0);  // the arm is in its transport pose
  ASSERT_TRUE(progress.holds("(arm-pose ptrt rotrt)"));
  // Observed: it is not (someone pushed it).
  EXPECT_TRUE(progress.set("(arm-pose ptrt rotrt)", false));
  EXPECT_FALSE(progress.holds("(arm-pose ptrt rotrt)"));
  EXPECT_EQ(progress.check(1), "precondition (arm-pose ptrt rotrt) does not hold");
  auto [step, why] = progress.first_blocked(1);
  EXPECT_EQ(step, 1);
  EXPECT_EQ(why, "precondition (arm-pose ptrt rotrt) does not hold");
  EXPECT_TRUE(progress.set("(arm-pose ptrt rotrt)", true));
  EXPECT_EQ(progress.first_blocked(1).first, -1);
}

TEST(PlanProgress, ObservationsNamingUnknownThingsAreRefused) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  PlanProgress progress(p.domain, p.problem, plan);
  EXPECT_FALSE(progress.set("(flying migralgine)", true));        // no such predicate
  EXPECT_FALSE(progress.set("(position migralgine mars)", true));  // no such object
  EXPECT_FALSE(progress.set("(position migralgine)", true));       // wrong arity
  EXPECT_FALSE(progress.set("position migralgine pt5", true));     // not a fact
  EXPECT_FALSE(progress.holds("(flying migralgine)"));
}

TEST(PlanProgress, ARestThatMissesTheGoalSaysSo) {
  auto p = fixtures::sam();
  plan::Plan plan = table2();
  plan.steps.pop_back();
  PlanProgress progress(p.domain, p.problem, plan);
  auto [step, why] = progress.first_blocked(0);
  EXPECT_EQ(step, static_cast<int>(plan.steps.size()));
  EXPECT_NE(why.find("(position migralgine pt5) does not hold"), std::string::npos) << why;
}
