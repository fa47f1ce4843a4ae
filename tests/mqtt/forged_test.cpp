// Forged replies and events (issue 16): the executor's side takes a reply only for the request it
// awaits, from the component it sent it to (the copy it claimed), and an event only if it names a
// request that component is carrying out. The base is played here by the test, so that what it
// sends, and when, is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include "../support/sam_robot.hpp"
#include "broker.hpp"
#include "hallway.hpp"
#include "mqtt/client.hpp"
#include "mqtt/remote_robot.hpp"
#include "wait.hpp"

namespace midas::mqtt {
namespace {

using testing::eventually;
using testing::TestBroker;

// A base that answers the claim and every command, and answers each tick with the events the test
// queued for it; before its next answer it publishes what the test queued with before_next(), as
// a forger reacting to the same message would.
class ScriptedBase {
 public:
  ScriptedBase(const BrokerOptions& b, const Topics& t) : topics_(t), client_(b, unique_client_id("scripted-base")) {
    client_.subscribe(t.command("base"));
    client_.subscribe(t.clock());
    client_.on_message([this](const std::string& topic, const std::string& payload) {
      std::lock_guard lock(mutex_);
      for (const auto& [t, p] : before_) client_.publish(t, p);
      before_.clear();
      if (topic == topics_.clock()) {
        ClockMessage k = decode_clock(payload);
        TickMessage answer{k.run, k.tick, std::move(events_), {}, "scripted"};
        events_.clear();
        client_.publish(topics_.tick("base"), encode(answer));
      } else {
        CommandMessage m = decode_command(payload, "base");
        commands_.push_back(m.command);
        client_.publish(topics_.reply("base"), encode(ReplyMessage{m.run, m.command.request_id, true, {}, "scripted"}));
      }
    });
    client_.on_connect([this] { client_.publish(topics_.availability("base"), "online", true); });
    client_.start();
  }
  // The network thread writes the members below; it must end before they do.
  ~ScriptedBase() { client_.stop(); }
  void emit_next_tick(robot::Event e) {
    std::lock_guard lock(mutex_);
    events_.push_back(std::move(e));
  }
  void before_next(const std::string& topic, const std::string& payload) {
    std::lock_guard lock(mutex_);
    before_.emplace_back(topic, payload);
  }
  std::size_t commands() {
    std::lock_guard lock(mutex_);
    return commands_.size();
  }

 private:
  Topics topics_;
  Client client_;
  std::mutex mutex_;
  std::vector<robot::Event> events_;
  std::vector<robot::Command> commands_;
  std::vector<std::pair<std::string, std::string>> before_;
};

class Forged : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(testing::have_mosquitto()) << "no " << testing::kMosquitto << " (scripts/setup installs mosquitto)";
    broker_ = std::make_unique<TestBroker>();
    base_ = std::make_unique<ScriptedBase>(parse_broker_url(broker_->url()), topics_);
    RemoteOptions o;
    o.robot = midas::testing::sam_robot();
    o.broker = parse_broker_url(broker_->url());
    o.prefix = topics_.prefix;
    o.components = {"base"};
    robot_ = std::make_unique<RemoteRobot>(world_, o);
    robot_->connect([this](const robot::Event& e) { events_.push_back(e.name + "#" + std::to_string(e.request_id)); });
    robot_->start();
    forger_ = std::make_unique<Client>(o.broker, unique_client_id("forger"));
    forger_->subscribe(topics_.prefix + "/#");  // to see its own messages come back
    forger_->on_message([this](const std::string&, const std::string& p) {
      std::lock_guard lock(seen_mutex_);
      seen_.push_back(p);
    });
    forger_->start();
    ASSERT_TRUE(eventually([&] { return forger_->connected(); }));
  }
  // The forger's network thread writes seen_, declared after it: it must end first.
  void TearDown() override { forger_.reset(); }
  // Published by the forger; once it came back to the forger, the broker has passed it on to the
  // executor's side too, before anything the test does next.
  void forge(const std::string& topic, const std::string& payload) {
    forger_->publish(topic, payload);
    ASSERT_TRUE(eventually([&] {
      std::lock_guard lock(seen_mutex_);
      return std::find(seen_.begin(), seen_.end(), payload) != seen_.end();
    }));
  }

  Topics topics_{"forged"};
  world::World world_ = testing::hallway();
  std::unique_ptr<TestBroker> broker_;
  std::unique_ptr<ScriptedBase> base_;
  std::unique_ptr<RemoteRobot> robot_;
  std::unique_ptr<Client> forger_;
  std::mutex seen_mutex_;
  std::vector<std::string> seen_;
  std::vector<std::string> events_;
};

TEST_F(Forged, AnEventNamingARequestTheBaseIsNotCarryingOutEndsNoDrive) {
  std::uint64_t id = robot_->send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}});
  base_->emit_next_tick({"Base_MoveFulfilled", {{"target", std::string("pt2")}}, 999});
  robot_->advance(std::chrono::milliseconds(10));
  EXPECT_EQ(events_, std::vector<std::string>{}) << "an event naming request #999 was taken";
  EXPECT_EQ(robot_->stats().dropped, 1u);
  // The base's own answer, naming the drive, ends it.
  base_->emit_next_tick({"Base_MoveFulfilled", {{"target", std::string("pt2")}}, id});
  robot_->advance(std::chrono::milliseconds(20));
  EXPECT_EQ(events_, std::vector<std::string>{"Base_MoveFulfilled#" + std::to_string(id)});
  // Once answered, the request is over: the same event again is not taken twice.
  base_->emit_next_tick({"Base_MoveFulfilled", {{"target", std::string("pt2")}}, id});
  robot_->advance(std::chrono::milliseconds(30));
  EXPECT_EQ(events_.size(), 1u);
  // A spontaneous event (no request) is the base's to send.
  base_->emit_next_tick({"Base_BumperPressed", {}, 0});
  robot_->advance(std::chrono::milliseconds(40));
  EXPECT_EQ(events_.back(), "Base_BumperPressed#0");
}

TEST_F(Forged, AnswersToATickNotYetSentOrFromAnotherCopyAreDropped) {
  std::uint64_t id = robot_->send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}});
  // A forged answer to the next tick, published before it, naming the drive.
  forge(topics_.tick("base"), encode(TickMessage{robot_->run_id(), 1, {{"Base_MoveFulfilled", {}, id}}, {}, "scripted"}));
  robot_->advance(std::chrono::milliseconds(10));
  EXPECT_EQ(events_, std::vector<std::string>{});
  EXPECT_EQ(robot_->stats().dropped, 1u);
  // One from a copy of the base that was not claimed, just before the base's own answer.
  base_->before_next(topics_.tick("base"),
                     encode(TickMessage{robot_->run_id(), 2, {{"Base_MoveFulfilled", {}, id}}, {}, "other"}));
  robot_->advance(std::chrono::milliseconds(20));
  EXPECT_EQ(events_, std::vector<std::string>{});
  EXPECT_EQ(robot_->stats().dropped, 2u);
  EXPECT_TRUE(robot_->dead_components().empty());
}

TEST_F(Forged, ARefusalNotFromTheBaseForTheRequestAwaitedFailsNothing) {
  const std::uint64_t run = robot_->run_id();
  // Refusals of the next request, published before it is sent: on the base's topic, on another
  // component's, of another run.
  forge(topics_.reply("base"), encode(ReplyMessage{run, 1, false, "forged: before the request", "scripted"}));
  forge(topics_.reply("arm"), encode(ReplyMessage{run, 1, false, "forged: on the arm's topic", "scripted"}));
  forge(topics_.reply("base"), encode(ReplyMessage{1, 1, false, "forged: another run", "scripted"}));
  EXPECT_EQ(robot_->stats().dropped, 3u);
  // And while it is awaited, just before the base's own reply: from a copy of the base that was
  // not claimed, and on the arm's topic.
  base_->before_next(topics_.reply("base"), encode(ReplyMessage{run, 1, false, "forged: another copy", "other"}));
  base_->before_next(topics_.reply("arm"), encode(ReplyMessage{run, 1, false, "forged: the arm's topic", "scripted"}));
  std::uint64_t id = 0;
  EXPECT_NO_THROW(id = robot_->send("base", "move_to", {{"target", std::string("pt2")}, {"heading", std::string("abm")}}));
  EXPECT_EQ(id, 1u);
  EXPECT_EQ(base_->commands(), 2u);  // the claim and the move
  EXPECT_EQ(robot_->stats().dropped, 5u);
  EXPECT_TRUE(robot_->dead_components().empty());
}

}  // namespace
}  // namespace midas::mqtt
