// The components as services through a real Mosquitto broker on loopback: the seed's scenario
// with each component in its own process gives what it gives in process; a killed component, a
// restarted broker, a broker gone for good, a door sensor, a broker that wants a password.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>
#include <thread>

#include "../support/sam_robot.hpp"
#include "broker.hpp"
#include "hallway.hpp"
#include "mission.hpp"
#include "wait.hpp"
#include "mqtt/client.hpp"
#include "mqtt/component_node.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_robot.hpp"
#include "world/route.hpp"
#include "../support/sam_facts.hpp"

namespace midas::mqtt {
namespace {

using testing::ChildProcess;
using testing::Outcome;
using testing::TestBroker;

// A missing broker fails the test, never skips it: scripts/setup installs mosquitto.
#define REQUIRE_MOSQUITTO() \
  ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)"

class Remote : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_MOSQUITTO();
    broker_ = std::make_unique<TestBroker>();
  }
  // One process per component ("base", ...) or one for several ("base,arm").
  void start_components(const std::vector<std::string>& groups) {
    for (const std::string& g : groups)
      components_.emplace_back(std::vector<std::string>{MIDAS_TEST_COMPONENT, std::to_string(broker_->port()), prefix_, g,
                                                        log_file()},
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
  // The request ids the component processes executed, from their logs ("base: base.move_to(...) #3").
  std::vector<std::uint64_t> executed_ids() const {
    std::ifstream in(log_file());
    std::vector<std::uint64_t> ids;
    std::regex line(R"(^\w+: \w+\.\w+\(.*\) #(\d+)$)");
    std::smatch m;
    for (std::string s; std::getline(in, s);)
      if (std::regex_match(s, m, line)) ids.push_back(std::stoull(m[1]));
    return ids;
  }
  static Outcome in_process() {
    world::World w = testing::hallway();
    world::RoutePlanner planner(w);
    robot::SimRobot robot(midas::testing::sam_robot(), w, planner);
    return testing::run_scenario(testing::table2_scenario(), robot);
  }

  std::string prefix_ = "midas-test";
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
  std::vector<ChildProcess> components_;
};

TEST_F(Remote, SeedScenarioWithEachComponentInItsOwnProcessIsAsInProcess) {
  Outcome local = in_process();
  ASSERT_EQ(local.final_state(), "PlanCompleted") << local.failure;

  start_components({"base", "arm", "gripper", "camera", "display"});
  RemoteRobot robot(world_, options());
  robot.start();
  Outcome remote = testing::run_scenario(testing::table2_scenario(), robot);
  EXPECT_EQ(remote.final_state(), "PlanCompleted") << remote.failure;
  EXPECT_EQ(remote.states, local.states);
  EXPECT_EQ(remote.events, local.events);
  EXPECT_EQ(remote.facts, local.facts);
  EXPECT_TRUE(midas::testing::holds(robot.state(), "(position migralgine pt5)"));
  EXPECT_TRUE(robot.dead_components().empty());
  // The migralgine lies out of the arm's reach from pt2 (hallway.hpp): the base's approach went
  // through the broker, and the arm, in another process, reached it from where the base stopped.
  const robot::Event* closer = nullptr;
  for (const robot::LoggedEvent& e : robot.events())
    if (e.event.name == "Base_ApproachFulfilled") closer = &e.event;
  ASSERT_NE(closer, nullptr);
  EXPECT_GT(std::get<double>(closer->fields.at("distance_m")), 0.4);

  // Every command reached its component exactly once.
  std::vector<std::uint64_t> ids = executed_ids();
  std::set<std::uint64_t> unique(ids.begin(), ids.end());
  EXPECT_EQ(unique.size(), ids.size());
  EXPECT_EQ(ids.size(), robot.commands().size());
}

TEST_F(Remote, AllComponentsInOneProcessIsAsInProcess) {
  Outcome local = in_process();
  start_components({"base,arm,gripper,camera,display"});
  {
    RemoteRobot robot(world_, options());
    robot.start();
    Outcome remote = testing::run_scenario(testing::table2_scenario(), robot);
    EXPECT_EQ(remote.states, local.states);
    EXPECT_EQ(remote.facts, local.facts);
  }  // the run ends: the components are free again

  // A second mission on the same components starts again from the world file's world.
  RemoteRobot again(world_, options());
  again.start();
  Outcome second = testing::run_scenario(testing::table2_scenario(), again);
  EXPECT_EQ(second.states, local.states);
  EXPECT_EQ(second.facts, local.facts);
}

TEST_F(Remote, KilledComponentMidActionEndsItsCommandWithTheFailureEvent) {
  start_components({"base", "arm", "gripper", "camera", "display"});
  RemoteRobot robot(world_, options());
  robot.start();
  bool killed = false;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    // The base is on its way from pt1 to pt2.
    if (!killed && testing::carrying_out(robot, "base", "move_to")) {
      components_[0].stop(SIGKILL);
      killed = true;
    }
  });
  ASSERT_TRUE(killed);
  EXPECT_EQ(out.final_state(), "PlanFailed");
  EXPECT_NE(out.failure.find("Base_MoveFailed"), std::string::npos) << out.failure;
  EXPECT_NE(out.failure.find("went offline"), std::string::npos) << out.failure;
  ASSERT_EQ(robot.dead_components().size(), 1u);
  EXPECT_EQ(robot.dead_components()[0].substr(0, 5), "base:");
  // PlanFailed's stops went to the arm, which is alive, and to the dead base without waiting.
  EXPECT_EQ(std::count(out.events.begin(), out.events.end(), "Base_MoveFailed"), 1);
}

TEST_F(Remote, BrokerRestartMidMissionLosesAndDoublesNoCommand) {
  Outcome local = in_process();
  start_components({"base,arm,gripper", "camera,display"});
  RemoteRobot robot(world_, options());
  robot.start();
  int restarts = 0;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    // Twice: while the base drives to pt2, and while the arm moves in front of the table (by the
    // commands in progress: between events the executor's copy of the world is not kept moving).
    bool moving = testing::carrying_out(robot, "base", "move_to") && restarts == 0;
    bool arm_moving = testing::carrying_out(robot, "arm", "move") && restarts == 1 && robot.state().waypoint == "pt2";
    if (moving || arm_moving) {
      broker_->restart();
      ++restarts;
    }
  });
  EXPECT_EQ(restarts, 2);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure;
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.events, local.events);
  EXPECT_EQ(out.facts, local.facts);
  EXPECT_GE(robot.stats().reconnections, 2u);
  std::vector<std::uint64_t> ids = executed_ids();
  std::set<std::uint64_t> unique(ids.begin(), ids.end());
  EXPECT_EQ(unique.size(), ids.size()) << "a command was executed twice";
  EXPECT_EQ(ids.size(), robot.commands().size()) << "a command was lost";
}

TEST_F(Remote, BrokerGoneForGoodStopsTheRunSafely) {
  start_components({"base,arm,gripper,camera,display"});
  RemoteOptions o = options();
  o.reconnect_timeout_s = 1.5;
  RemoteRobot robot(world_, o);
  robot.start();
  bool stopped = false;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    if (!stopped && testing::carrying_out(robot, "base", "move_to")) {
      broker_->stop();
      stopped = true;
    }
  });
  EXPECT_TRUE(robot.link_lost());
  EXPECT_NE(robot.link_error().find("could not be reached"), std::string::npos);
  EXPECT_EQ(out.result.reason, exec::EndReason::StopRequested);
  ASSERT_FALSE(out.result.agents.empty());
  EXPECT_EQ(out.result.agents.front().status, exec::AgentStatus::Stopped);
  EXPECT_FALSE(midas::testing::holds(robot.state(), "(position migralgine pt5)"));
}

TEST_F(Remote, DoorSensorReportingClosedIsAWorldChange) {
  start_components({"base,arm,gripper,camera,display"});
  RemoteRobot robot(world_, options());
  robot.start();
  Client sensor(parse_broker_url(broker_->url()), unique_client_id("door-sensor"));
  sensor.start();
  bool published = false;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    // The base has left pt3 for pt4, through the hall door.
    const auto& cmds = robot.commands();
    bool to_pt4 = !cmds.empty() && cmds.back().command.verb == "move_to" &&
                  std::get<std::string>(cmds.back().command.args.at("target")) == "pt4";
    if (!published && to_pt4 && testing::carrying_out(robot, "base", "move_to") && sensor.connected()) {
      sensor.publish(prefix_ + "/home/door/hall", "closed");
      published = true;
      // The next ticks take microseconds of wall clock: let the sensor's message arrive first.
      testing::eventually([&] { return robot.home_changes().size() == 1 || !robot.state().door_open("hall"); });
    }
  });
  ASSERT_TRUE(published);
  ASSERT_EQ(robot.home_changes().size(), 1u);
  EXPECT_EQ(robot.home_changes()[0].door, "hall");
  EXPECT_FALSE(robot.home_changes()[0].open);
  EXPECT_FALSE(robot.state().door_open("hall"));
  EXPECT_EQ(out.final_state(), "PlanFailed");
  EXPECT_NE(out.failure.find("Base_MoveFailed"), std::string::npos) << out.failure;
}

TEST_F(Remote, RepeatedCommandIsAnsweredAgainNotExecutedTwice) {
  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = parse_broker_url(broker_->url());
  no.prefix = prefix_;
  no.components = {"arm"};
  ComponentNode node(world_, no);
  node.start();
  std::mutex m;  // declared before the probe, whose network thread writes them, so they outlive it
  std::vector<std::string> replies;
  Client probe(no.broker, unique_client_id("probe"));
  probe.subscribe(prefix_ + "/arm/reply");
  probe.on_message([&](const std::string&, const std::string& p) {
    std::lock_guard lock(m);
    replies.push_back(p);
  });
  probe.start();
  auto until = [](auto pred) {
    for (int i = 0; i < 500 && !pred(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return pred();
  };
  ASSERT_TRUE(until([&] { return probe.connected() && node.serving(); }));
  probe.publish(prefix_ + "/arm/command", encode(CommandMessage{99, {"arm", kClaimVerb, {}, 0}}));
  robot::Command c{"arm", "move", {{"position", std::string("ptrt")}, {"rotation", std::string("rotrt")}}, 5};
  std::string payload = encode(CommandMessage{99, c});
  probe.publish(prefix_ + "/arm/command", payload);
  probe.publish(prefix_ + "/arm/command", payload);
  probe.publish(prefix_ + "/arm/command", "{garbage");
  ASSERT_TRUE(until([&] {
    std::lock_guard lock(m);
    return replies.size() == 3;
  }));
  ASSERT_TRUE(until([&] { return node.stats().malformed == 1; }));
  EXPECT_EQ(node.stats().commands_executed, 1u);
  EXPECT_EQ(node.stats().commands_repeated, 1u);
  EXPECT_EQ(node.executed(), std::vector<std::uint64_t>{5});
  std::lock_guard lock(m);
  EXPECT_TRUE(decode_reply(replies[0]).ok);  // the claim
  EXPECT_EQ(decode_reply(replies[0]).id, 0u);
  EXPECT_EQ(replies[1], replies[2]);
  EXPECT_TRUE(decode_reply(replies[1]).ok);
  EXPECT_EQ(decode_reply(replies[1]).node, node.node());
}

TEST(RemoteAuth, UsernameAndPassword) {
  REQUIRE_MOSQUITTO();
  TestBroker broker(std::vector<TestBroker::User>{{"robot", "s3cret"}});
  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = parse_broker_url(broker.url());
  no.broker.username = "robot";
  no.broker.password = "s3cret";
  world::World w = testing::hallway();  // outlives the node, which keeps a reference to it
  ComponentNode node(w, no);
  node.start();

  RemoteOptions bad;

  bad.robot = midas::testing::sam_robot();
  bad.broker = parse_broker_url(broker.url());
  bad.broker.username = "robot";
  bad.broker.password = "wrong";
  bad.start_timeout_s = 2;
  RemoteRobot intruder(w, bad);
  try {
    intruder.start();
    ADD_FAILURE() << "a wrong password was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the MQTT broker at " + broker.url() + " refused the username/password"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("not authori"), std::string::npos) << e.what();
  }

  RemoteOptions good = bad;
  good.broker.password = "s3cret";
  good.start_timeout_s = 10;
  RemoteRobot robot(w, good);
  EXPECT_NO_THROW(robot.start());
}

// A command cut short by its component's death ends with the failure event its state waits for:
// the description's failure answer of that command.
TEST(RemoteFailure, TheEventOfEachComponentAndVerb) {
  const robot::RobotDescription& sam = midas::testing::sam_robot();
  EXPECT_EQ(failure_event(sam, "base", "move_to"), "Base_MoveFailed");
  EXPECT_EQ(failure_event(sam, "base", "approach"), "Base_ApproachFailed");
  EXPECT_EQ(failure_event(sam, "base", "stop"), "");
  EXPECT_EQ(failure_event(sam, "arm", "move"), "Manus_ArmCommandFailed");
  EXPECT_EQ(failure_event(sam, "gripper", "open"), "Manus_ArmCommandFailed");
  EXPECT_EQ(failure_event(sam, "camera", "recognize"), "Camera_ObjectNotFound");
  EXPECT_EQ(failure_event(sam, "display", "show"), "");
  EXPECT_EQ(failure_event(sam, "toaster", "toast"), "");
}

// Another robot's description gives its own events: nothing of SAM's is built in.
TEST(RemoteFailure, TheEventsComeFromTheDescription) {
  std::string file = std::string(MIDAS_SOURCE_DIR) + "/examples/caddy/robot.yaml";
  robot::RobotDescription caddy = robot::read_robot_description(read_file(file), file);
  for (const robot::ComponentSpec& c : caddy.components)
    for (const robot::CommandSpec& cmd : c.commands) {
      std::string e = failure_event(caddy, c.name, cmd.verb);
      if (e.empty()) continue;
      ASSERT_NE(caddy.event(e), nullptr) << e;
      EXPECT_TRUE(caddy.event(e)->failure) << e;
      EXPECT_NE(std::find(cmd.answers.begin(), cmd.answers.end(), e), cmd.answers.end()) << c.name << "." << cmd.verb;
    }
  EXPECT_THROW(RemoteRobot(midas::mqtt::testing::hallway(), RemoteOptions{}), std::invalid_argument);
}

TEST(RemoteStart, MissingComponentsAreNamed) {
  REQUIRE_MOSQUITTO();
  TestBroker broker;
  world::World w = testing::hallway();
  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = parse_broker_url(broker.url());
  no.components = {"base", "arm", "gripper"};
  ComponentNode node(w, no);
  node.start();
  RemoteOptions o;
  o.robot = midas::testing::sam_robot();
  o.broker = parse_broker_url(broker.url());
  o.start_timeout_s = 2;
  RemoteRobot robot(w, o);
  try {
    robot.start();
    ADD_FAILURE() << "started without camera and display";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("components not online"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("camera, display"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace midas::mqtt
