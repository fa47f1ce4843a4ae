// The components belong to one run at a time, and each is served by one copy (issue 16): a stray
// message of another run is ignored, a second executor is refused while one owns the components,
// a second copy of a component refuses to serve.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <set>

#include "broker.hpp"
#include "cli.hpp"
#include "hallway.hpp"
#include "mission.hpp"
#include "../support/sam_robot.hpp"
#include "mqtt/client.hpp"
#include "mqtt/component_node.hpp"
#include "mqtt/remote_robot.hpp"
#include "robot/sim_robot.hpp"
#include "wait.hpp"
#include "world/route.hpp"

namespace midas::mqtt {
namespace {

using testing::ChildProcess;
using testing::eventually;
using testing::Outcome;
using testing::TestBroker;
using testing::text_of;

class Ownership : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
    broker_ = std::make_unique<TestBroker>();
    components_.emplace_back(std::vector<std::string>{MIDAS_TEST_COMPONENT, std::to_string(broker_->port()), prefix_,
                                                      "base,arm,gripper,camera,display", log_file()},
                             broker_->dir().file("components.out"));
  }
  RemoteOptions options() const {
    RemoteOptions o;
    o.robot = midas::testing::sam_robot();
    o.broker = parse_broker_url(broker_->url());
    o.prefix = prefix_;
    o.answer_timeout_s = 20;
    return o;
  }
  std::string log_file() const { return broker_->dir().file("components.log"); }
  std::string log() const {
    std::ifstream in(log_file());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  // The request ids the component process executed ("base: base.move_to(...) #3").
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

  std::string prefix_ = "owned";
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
  std::vector<ChildProcess> components_;
};

// Issue 16: 31 bytes on the display's command topic made the base forget its drive.
TEST_F(Ownership, AStrayMessageOfAnotherRunIsIgnoredNotObeyed) {
  Outcome local = in_process();
  RemoteRobot robot(world_, options());
  robot.start();
  Client stray(parse_broker_url(broker_->url()), unique_client_id("stray"));
  stray.start();
  ASSERT_TRUE(eventually([&] { return stray.connected(); }));
  Topics t{prefix_};
  int sent = 0;
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot, [&](exec::Executor&) {
    if (sent < 3 && testing::carrying_out(robot, "base", "move_to")) {  // the base on its way to pt2
      stray.publish(t.command("display"), R"({"run":1,"id":1,"verb":"stop"})");
      stray.publish(t.command("base"), R"({"run":1,"id":1,"verb":"stop"})");
      stray.publish(t.clock(), R"({"run":1,"tick":1,"t_ns":0,"full":true,"world":{}})");
      stray.publish(t.command("base"), R"({"run":1,"id":0,"verb":"claim"})");  // not while the run is active
      ++sent;
    }
  });
  EXPECT_EQ(sent, 3);
  EXPECT_EQ(out.final_state(), "PlanCompleted") << out.failure;
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.events, local.events);
  EXPECT_EQ(out.facts, local.facts);
  std::string text = log();
  EXPECT_NE(text.find("display: ignored display.stop() #1 of run 1: the node belongs to run " +
                      std::to_string(robot.run_id())),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("base: refused the claim of run 1"), std::string::npos) << text;
  EXPECT_EQ(text.find("run 1: the world as the world file describes it"), std::string::npos) << text;
}

// Issue 16: two `midas run` at once were both accepted; the components reset 11,169 times.
TEST_F(Ownership, ASecondExecutorIsRefusedWhileOneOwnsTheComponents) {
  Outcome local = in_process();
  auto first = std::make_unique<RemoteRobot>(world_, options());
  first->start();
  RemoteRobot second(world_, options());
  std::string e = text_of([&] { second.start(); });
  EXPECT_NE(e.find("belong to another run"), std::string::npos) << e;
  EXPECT_NE(e.find("the base belongs to run " + std::to_string(first->run_id()) + ", whose executor is still active"),
            std::string::npos)
      << e;
  // The first run goes on as if the second had never tried.
  Outcome out = testing::run_scenario(testing::table2_scenario(), *first);
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.facts, local.facts);
  std::vector<std::uint64_t> ids = executed_ids();
  EXPECT_EQ(ids.size(), first->commands().size());
  // Once it ends, the components are free for the next run, which starts from the world file.
  first.reset();
  RemoteRobot third(world_, options());
  EXPECT_NO_THROW(third.start());
  Outcome again = testing::run_scenario(testing::table2_scenario(), third);
  EXPECT_EQ(again.states, local.states);
  EXPECT_EQ(again.facts, local.facts);
}

// An executor that dies without a word frees the components through its last will.
TEST_F(Ownership, AKilledExecutorFreesTheComponents) {
  ChildProcess executor({MIDAS_BINARY, "run", std::string(MIDAS_SOURCE_DIR) + "/examples/sam", "--goal",
                         "bring migralgine to the person", "--broker", broker_->url(), "--topic-prefix", "owned-cli"},
                        broker_->dir().file("run.out"));
  ChildProcess components({MIDAS_BINARY, "component", "all", "--robot", MIDAS_SOURCE_DIR "/examples/sam", "--broker", broker_->url(), "--topic-prefix", "owned-cli"},
                          broker_->dir().file("component.out"));
  auto text = [&](const std::string& f) {
    std::ifstream in(broker_->dir().file(f));
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  // The run is under way once the components executed its first command.
  ASSERT_TRUE(eventually([&] { return text("component.out").find(" #1") != std::string::npos; }))
      << text("component.out") << text("run.out");
  executor.stop(SIGKILL);
  ASSERT_TRUE(eventually([&] { return text("component.out").find("its executor has ended") != std::string::npos; }))
      << text("component.out");
  testing::CliRun r = testing::midas("run examples/sam --goal 'bring migralgine to the person' --topic-prefix owned-cli --broker " +
                                     broker_->url());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("goal reached: (position migralgine pt5)"), std::string::npos) << r.out;
}

// Issue 16: two copies of one component both executed every command.
TEST_F(Ownership, ASecondCopyOfAComponentRefusesToServe) {
  Outcome local = in_process();
  {
    RemoteRobot probe(world_, options());
    probe.start();  // the first copies serve
  }
  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = parse_broker_url(broker_->url());
  no.prefix = prefix_;
  no.components = {"base"};
  ComponentNode copy(world_, no);
  copy.start();
  ASSERT_TRUE(eventually([&] { return !copy.fatal_error().empty(); })) << "the second copy serves";
  EXPECT_NE(copy.fatal_error().find("another copy of the base (node "), std::string::npos) << copy.fatal_error();
  EXPECT_FALSE(copy.serving());

  RemoteRobot robot(world_, options());
  robot.start();
  Outcome out = testing::run_scenario(testing::table2_scenario(), robot);
  EXPECT_EQ(out.states, local.states);
  EXPECT_EQ(out.facts, local.facts);
  EXPECT_EQ(copy.stats().commands_executed, 0u);
  EXPECT_EQ(copy.stats().ticks, 0u);
  std::vector<std::uint64_t> ids = executed_ids();
  EXPECT_EQ(std::set<std::uint64_t>(ids.begin(), ids.end()).size(), robot.commands().size());
}

// `midas component` says so and exits 1.
TEST_F(Ownership, ASecondCopyFromTheCommandLineExitsSayingWhy) {
  {
    RemoteRobot probe(world_, options());
    probe.start();
  }
  testing::CliRun r = testing::midas("component base -q --broker " + broker_->url() + " --topic-prefix " + prefix_ +
                                     " --robot " + std::string(MIDAS_SOURCE_DIR) + "/examples/sam");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("another copy of the base"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stop the other one first"), std::string::npos) << r.out;
}

// Two copies started at once: exactly one serves.
TEST(OwnershipRace, OfTwoCopiesStartedAtOnceOneServes) {
  ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
  TestBroker broker;
  world::World w = testing::hallway();
  NodeOptions no;
  no.robot = midas::testing::sam_robot();
  no.broker = parse_broker_url(broker.url());
  no.components = {"arm"};
  ComponentNode a(w, no), b(w, no);
  a.start();
  b.start();
  ASSERT_TRUE(eventually([&] { return (a.serving() || !a.fatal_error().empty()) && (b.serving() || !b.fatal_error().empty()); }));
  EXPECT_NE(a.serving(), b.serving()) << a.fatal_error() << " / " << b.fatal_error();
}

}  // namespace
}  // namespace midas::mqtt
