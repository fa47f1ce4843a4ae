// MQTT 5 (--mqtt-version 5, libmosquitto's v5 API): the seed scenario through a TLS broker with a
// password speaks MQTT 5 on every connection (the broker's log says so) and gives what it gives
// in process; a refusal carries MQTT 5's reason; `midas component` and `midas run` reach the goal.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>

#include "../support/sam_robot.hpp"
#include "broker.hpp"
#include "cli.hpp"
#include "hallway.hpp"
#include "mission.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/component_node.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_robot.hpp"
#include "wait.hpp"
#include "world/route.hpp"

namespace midas::mqtt {
namespace {

using testing::TestBroker;

class Mqtt5 : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
    broker_ = std::make_unique<TestBroker>(TestBroker::Config{{{"robot", "s3cret"}}, true, false});
  }
  BrokerOptions v5(const std::string& password) const {
    return broker_options(broker_->url(), {"robot", password, broker_->pki().ca(), "", "", "5"});
  }
  // The protocol of each client the broker saw connect: "p5" for MQTT 5, "p2" for 3.1.1
  // (Mosquitto's "New client connected from ... as ID (p5, c1, k10, u'robot')").
  std::vector<std::string> protocols_seen() const {
    std::ifstream in(broker_->log());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::regex connected(R"(New client connected from \S+ as \S+ \((p\d),)");
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), connected); it != std::sregex_iterator(); ++it)
      out.push_back((*it)[1]);
    return out;
  }
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
};

TEST_F(Mqtt5, SeedScenarioThroughTlsSpeaksMqtt5AndIsAsInProcess) {
  world::RoutePlanner planner(world_);
  robot::SimRobot sim(midas::testing::sam_robot(), world_, planner);
  testing::Outcome local = testing::run_scenario(testing::table2_scenario(), sim);

  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = v5("s3cret");
  ComponentNode components(world_, no);
  components.start();
  RemoteOptions ro;
  ro.robot = midas::testing::sam_robot();
  ro.broker = v5("s3cret");
  RemoteRobot robot(world_, ro);
  robot.start();
  testing::Outcome out = testing::run_scenario(testing::table2_scenario(), robot);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure;
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.facts, local.facts);

  // The five components and the executor's side, each on MQTT 5.
  std::vector<std::string> seen = protocols_seen();
  EXPECT_EQ(seen, std::vector<std::string>(6, "p5"));
}

TEST_F(Mqtt5, RefusedLoginCarriesTheMqtt5Reason) {
  RemoteOptions ro;
  ro.robot = midas::testing::sam_robot();
  ro.broker = v5("wrong");
  ro.start_timeout_s = 60;
  RemoteRobot robot(world_, ro);
  std::string e = testing::text_of([&] { robot.start(); });
  EXPECT_NE(e.find("the MQTT broker at " + broker_->url() + " refused the username/password (user 'robot'): Not authorized"),
            std::string::npos)
      << e;
  EXPECT_EQ(protocols_seen(), std::vector<std::string>{}) << "refused clients are not 'connected'";
}

TEST_F(Mqtt5, ComponentAndRunReachTheGoal) {
  std::string flags = " --broker " + broker_->url() + " --cafile " + broker_->pki().ca() +
                      " --username robot --mqtt-version 5 --topic-prefix midas5";
  testing::ChildProcess components({MIDAS_BINARY, "component", "all", "--robot", MIDAS_SOURCE_DIR "/examples/sam", "-q", "--broker", broker_->url(), "--cafile",
                                    broker_->pki().ca(), "--username", "robot", "--password", "s3cret",
                                    "--mqtt-version", "5", "--topic-prefix", "midas5"},
                                   broker_->dir().file("component.out"));
  testing::CliRun r = testing::midas("run examples/sam --goal 'bring migralgine to the person'" + flags,
                                     "MIDAS_BROKER_PASSWORD=s3cret");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("goal reached: (position migralgine pt5)"), std::string::npos) << r.out;
  EXPECT_EQ(protocols_seen(), std::vector<std::string>(6, "p5"));
}

}  // namespace
}  // namespace midas::mqtt
