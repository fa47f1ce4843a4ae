// A broker restarted as a service manager restarts it (issue 16): SIGTERM, on which Mosquitto
// publishes every client's last will ("offline") on its way down, then started again on the same
// port; with and without persistence (Debian's default keeps retained messages, stale "offline"
// wills among them), and a SIGKILL restart with persistence. None of them is a component's death:
// the mission ends as in process, every command executed once. A component that really died while
// the broker was away is found out once it is back, by its silence.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "broker.hpp"
#include "hallway.hpp"
#include "mission.hpp"
#include "../support/sam_robot.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_robot.hpp"
#include "world/route.hpp"

namespace midas::mqtt {
namespace {

using testing::ChildProcess;
using testing::Outcome;
using testing::TestBroker;

struct Restart {
  const char* name;
  int signal;
  bool persistence;
};

class BrokerRestart : public ::testing::TestWithParam<Restart> {
 protected:
  void SetUp() override {
    ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
    TestBroker::Config config;
    config.persistence = GetParam().persistence;
    broker_ = std::make_unique<TestBroker>(config);
    for (const char* group : {"base,arm,gripper", "camera,display"})
      components_.emplace_back(std::vector<std::string>{MIDAS_TEST_COMPONENT, std::to_string(broker_->port()), prefix_,
                                                        group, log_file()},
                               broker_->dir().file("components.out"));
  }
  RemoteOptions options() const {
    RemoteOptions o;
    o.robot = midas::testing::sam_robot();
    o.broker = parse_broker_url(broker_->url());
    o.prefix = prefix_;
    o.answer_timeout_s = 10;
    return o;
  }
  std::string log_file() const { return broker_->dir().file("components.log"); }
  std::vector<std::uint64_t> executed_ids() const {
    std::ifstream in(log_file());
    std::vector<std::uint64_t> ids;
    std::regex line(R"(^\w+: \w+\.\w+\(.*\) #(\d+)$)");
    std::smatch m;
    for (std::string s; std::getline(in, s);)
      if (std::regex_match(s, m, line)) ids.push_back(std::stoull(m[1]));
    return ids;
  }

  std::string prefix_ = "restart";
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
  std::vector<ChildProcess> components_;
};

TEST_P(BrokerRestart, IsNoComponentsDeathAndTheMissionEndsAsInProcess) {
  world::World w = testing::hallway();
  world::RoutePlanner planner(w);
  robot::SimRobot sim(midas::testing::sam_robot(), w, planner);
  Outcome local = testing::run_scenario(testing::table2_scenario(), sim);

  RemoteRobot robot(world_, options());
  robot.start();
  int restarts = 0;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    // Twice: while the base drives to pt2, and while the arm moves in front of the table.
    bool driving = testing::carrying_out(robot, "base", "move_to") && restarts == 0;
    bool arm_moving = testing::carrying_out(robot, "arm", "move") && restarts == 1 && robot.state().waypoint == "pt2";
    if (driving || arm_moving) {
      broker_->restart(GetParam().signal);
      ++restarts;
    }
  });
  EXPECT_EQ(restarts, 2);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure;
  EXPECT_TRUE(robot.dead_components().empty()) << robot.dead_components().front();
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.events, local.events);
  EXPECT_EQ(out.facts, local.facts);
  EXPECT_GE(robot.stats().reconnections, 2u);
  std::vector<std::uint64_t> ids = executed_ids();
  EXPECT_EQ(std::set<std::uint64_t>(ids.begin(), ids.end()).size(), ids.size()) << "a command was executed twice";
  EXPECT_EQ(ids.size(), robot.commands().size()) << "a command was lost";
}

// The base's process dies while the broker is down: no will reaches anyone, and a retained
// "online" (with persistence) says nothing either; its silence after the reconnection does.
TEST_P(BrokerRestart, AComponentThatDiedMeanwhileIsFoundOutByItsSilence) {
  RemoteOptions o = options();
  o.answer_timeout_s = 3;
  RemoteRobot robot(world_, o);
  robot.start();
  bool done = false;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    if (!done && testing::carrying_out(robot, "base", "move_to")) {  // the base on its way to pt2
      broker_->stop(GetParam().signal);
      components_[0].stop(SIGKILL);  // base, arm and gripper
      broker_->start();
      done = true;
    }
  });
  ASSERT_TRUE(done);
  EXPECT_EQ(out.final_state(), "PlanFailed");
  EXPECT_NE(out.failure.find("Base_MoveFailed"), std::string::npos) << out.failure;
  std::vector<std::string> dead = robot.dead_components();
  ASSERT_FALSE(dead.empty());
  EXPECT_EQ(dead.front().substr(0, 5), "base:") << dead.front();
  EXPECT_NE(dead.front().find("did not answer"), std::string::npos) << dead.front();
}

INSTANTIATE_TEST_SUITE_P(Mosquitto, BrokerRestart,
                         ::testing::Values(Restart{"SigtermNoPersistence", SIGTERM, false},
                                           Restart{"SigtermPersistence", SIGTERM, true},
                                           Restart{"SigkillPersistence", SIGKILL, true}),
                         [](const ::testing::TestParamInfo<Restart>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace midas::mqtt
