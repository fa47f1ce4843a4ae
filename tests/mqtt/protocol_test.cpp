// The MQTT messages and the broker URL, without a broker.
#include <gtest/gtest.h>

#include <functional>

#include "common/diagnostic.hpp"
#include "hallway.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/protocol.hpp"
#include "../support/sam_facts.hpp"

namespace midas::mqtt {
namespace {

TEST(BrokerUrl, HostAndPort) {
  BrokerOptions b = parse_broker_url("mqtt://localhost:1884");
  EXPECT_EQ(b.host, "localhost");
  EXPECT_EQ(b.port, 1884);
  EXPECT_FALSE(b.tls);
  EXPECT_EQ(parse_broker_url("mqtt://10.0.0.7").port, 1883);
  BrokerOptions s = parse_broker_url("mqtts://broker.home/");
  EXPECT_TRUE(s.tls);
  EXPECT_EQ(s.port, 8883);
  EXPECT_EQ(parse_broker_url("mqtt://[::1]:1999").host, "::1");
  EXPECT_EQ(broker_text(parse_broker_url("mqtt://[::1]:1999")), "mqtt://[::1]:1999");
}

TEST(BrokerUrl, ErrorsNameTheFieldAndTheProblem) {
  for (const char* bad : {"http://host", "mqtt://", "mqtt://:1883", "mqtt://host:0", "mqtt://host:99999",
                          "mqtt://host:12a", "mqtt://user@host", "mqtt://host/path", "host:1883"}) {
    try {
      parse_broker_url(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostics().front().where.file, "--broker") << bad;
      EXPECT_NE(e.diagnostics().front().message.find(bad), std::string::npos) << e.diagnostics().front().message;
    }
  }
}

TEST(Messages, RoundTrip) {
  robot::Command c{"base", "move_to", {{"target", std::string("pt2")}, {"n", std::int64_t{-3}}, {"on", true}}, 42};
  CommandMessage back = decode_command(encode(CommandMessage{7, c}), "base");
  EXPECT_EQ(back.run, 7u);
  EXPECT_EQ(robot::command_text(back.command), robot::command_text(c));

  TickMessage t{7, 12, {{"Base_MoveFailed", {{"reason", std::string("door \"hall\" closed")}, {"x", 1.25}}, 42}}, {}, "n1"};
  t.world["base.waypoint"] = "\"pt2\"";
  TickMessage tb = decode_tick(encode(t));
  ASSERT_EQ(tb.events.size(), 1u);
  EXPECT_EQ(robot::event_text(tb.events[0]), robot::event_text(t.events[0]));
  EXPECT_EQ(std::get<double>(tb.events[0].fields.at("x")), 1.25);
  EXPECT_EQ(tb.world, t.world);
  EXPECT_EQ(tb.node, "n1");

  ReplyMessage r = decode_reply(encode(ReplyMessage{7, 42, false, "arm.move: argument 'position' is missing", "n1"}));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "arm.move: argument 'position' is missing");
  EXPECT_EQ(r.node, "n1");

  ExecutorState x = decode_executor(encode(ExecutorState{7, true}));
  EXPECT_EQ(x.run, 7u);
  EXPECT_TRUE(x.active);
  ProbeMessage pm = decode_probe(encode(ProbeMessage{"n2", true}));
  EXPECT_EQ(pm.node, "n2");
  EXPECT_TRUE(pm.serving);
  EXPECT_THROW(decode_probe(R"({"node":"","serving":true})"), ProtocolError);
  EXPECT_THROW(decode_executor(R"({"run":-1,"active":true})"), ProtocolError);

  ClockMessage k{7, 3, std::chrono::milliseconds(30), true, {{"door.hall", "false"}}};
  ClockMessage kb = decode_clock(encode(k));
  EXPECT_EQ(kb.t, k.t);
  EXPECT_TRUE(kb.full);
  EXPECT_EQ(kb.world, k.world);
}

TEST(Messages, MalformedPayloadsAreProtocolErrors) {
  EXPECT_THROW(decode_command("not json", "base"), ProtocolError);
  EXPECT_THROW(decode_command("[1,2]", "base"), ProtocolError);
  EXPECT_THROW(decode_command(R"({"run":1,"verb":"stop"})", "base"), ProtocolError);  // no id
  EXPECT_THROW(decode_command(R"({"run":1,"id":"x","verb":"stop"})", "base"), ProtocolError);
  EXPECT_THROW(decode_command(R"({"run":1,"id":-2,"verb":"stop"})", "base"), ProtocolError);
  EXPECT_THROW(decode_command(R"({"run":1,"id":1e300,"verb":"stop"})", "base"), ProtocolError);
  EXPECT_THROW(decode_command(R"({"run":1,"id":2,"verb":"stop","args":{"a":[1]}})", "base"), ProtocolError);
  EXPECT_THROW(decode_tick(R"({"run":1,"tick":2,"events":{}})"), ProtocolError);
  EXPECT_THROW(decode_tick(R"({"run":1,"tick":2,"events":[{"fields":{}}]})"), ProtocolError);
  EXPECT_THROW(decode_clock(R"({"run":1,"tick":2,"t_ns":-5})"), ProtocolError);
  EXPECT_THROW(decode_reply(R"({"run":1,"id":2})"), ProtocolError);
  // Every prefix of a valid message is refused, never a crash.
  std::string good = encode(TickMessage{1, 2, {{"E", {{"a", std::string("b")}}, 3}}, {{"gripper.open", "true"}}, "n1"});
  for (std::size_t n = 0; n < good.size(); ++n) EXPECT_THROW(decode_tick(good.substr(0, n)), ProtocolError) << n;
}

// JSON nested `depth` levels: {"run":1,"tick":2,"world":{"k":[[[...]]]}} when `in_world`, else a
// bare [[[...]]].
std::string nested(int depth, bool in_world) {
  std::string inner = std::string(static_cast<std::size_t>(depth), '[') + std::string(static_cast<std::size_t>(depth), ']');
  return in_world ? R"({"run":1,"tick":2,"t_ns":0,"world":{"k":)" + inner + "}}" : inner;
}

// Anyone who can publish on the broker can send these: 100,000 levels (200 KB) made every
// decoder's caller overflow its stack (issue 16). Refused before any document is built, saying why.
TEST(Messages, DeepOrHugePayloadsAreRefusedNotACrash) {
  for (bool in_world : {false, true}) {
    std::string deep = nested(100000, in_world);
    std::string why = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
    auto refused = [&](const std::function<void()>& f) {
      try {
        f();
        return std::string("accepted");
      } catch (const ProtocolError& e) {
        return std::string(e.what());
      }
    };
    EXPECT_NE(refused([&] { decode_clock(deep); }).find("clock: " + why), std::string::npos) << in_world;
    EXPECT_NE(refused([&] { decode_tick(deep); }).find("tick: " + why), std::string::npos);
    EXPECT_NE(refused([&] { decode_reply(deep); }).find("reply: " + why), std::string::npos);
    EXPECT_NE(refused([&] { decode_command(deep, "base"); }).find("command: " + why), std::string::npos);
    EXPECT_EQ(decode_door(deep), std::nullopt);
    EXPECT_EQ(decode_door(R"({"state":)" + deep + "}"), std::nullopt);
  }
  // The limit itself: the world's value may nest to the limit (the message is one level, the
  // world another), not one more.
  EXPECT_NO_THROW(decode_clock(nested(kMaxJsonDepth - 2, true)));
  EXPECT_THROW(decode_clock(nested(kMaxJsonDepth - 1, true)), ProtocolError);
  EXPECT_NO_THROW(check_json_limits(nested(kMaxJsonDepth, false), "x"));
  EXPECT_THROW(check_json_limits(nested(kMaxJsonDepth + 1, false), "x"), ProtocolError);
  // Brackets inside a string are text, not depth.
  EXPECT_NO_THROW(check_json_limits("\"" + std::string(100000, '[') + "\"", "x"));
  // Size: up to kMaxPayloadBytes; one byte more is refused before it is read.
  std::string big = R"({"run":1,"tick":2,"t_ns":0,"world":{"k":")";
  big += std::string(kMaxPayloadBytes - big.size() - 3, 'x') + "\"}}";
  ASSERT_EQ(big.size(), kMaxPayloadBytes);
  EXPECT_NO_THROW(decode_clock(big));
  big.insert(big.size() - 3, "x");
  try {
    decode_clock(big);
    ADD_FAILURE() << "a payload over the limit was accepted";
  } catch (const ProtocolError& e) {
    EXPECT_NE(std::string(e.what()).find("payload of " + std::to_string(kMaxPayloadBytes + 1) + " bytes"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(decode_door(std::string(kMaxPayloadBytes + 1, ' ') + "closed"), std::nullopt);
}

TEST(WorldState, ChangesCarryOneCopyToAnother) {
  world::World w = testing::hallway();
  robot::SimWorld sim_a(w), b(w);
  robot::RobotState a = sim_a.state();
  b.robot_waypoint = "";
  b.robot_pose = {{1.2345678901234, 0.8}, 0.1};
  b.distance_driven_m = 0.4321;
  b.set_door("hall", false);
  b.gripper_open = true;
  b.grip("migralgine");
  WorldState changes = world_changes(world_state(a), world_state(b.state()));
  EXPECT_TRUE(changes.count("door.hall"));
  EXPECT_TRUE(changes.count("item.migralgine"));
  EXPECT_FALSE(changes.count("arm.position"));
  apply_world(a, changes);
  EXPECT_EQ(world_state(a), world_state(b.state()));
  EXPECT_EQ(midas::testing::sam_facts(a), midas::testing::sam_facts(b));
  EXPECT_FALSE(a.door_open("hall"));
  EXPECT_EQ(a.pose.at.x, 1.2345678901234);  // doubles travel exactly
  EXPECT_EQ(a.nearest_waypoint, b.nearest_waypoint());
  // A simulated component's process takes them into its own world.
  sim_a.assign(a);
  EXPECT_EQ(world_state(sim_a.state()), world_state(b.state()));
  EXPECT_FALSE(sim_a.door_open("hall"));

  EXPECT_THROW(apply_world(a, {{"base.pose", "[1]"}}), ProtocolError);
  EXPECT_THROW(apply_world(a, {{"item.migralgine", R"({"place":"moon","scene":"","waypoint":"","missing":false})"}}),
               ProtocolError);
  apply_world(a, {{"item.unknown", "{}"}, {"door.unknown", "true"}});  // not in this world: ignored
}

// Where an item lies travels too: the arm's process judges its reach from it.
TEST(WorldState, WhereAnItemLiesTravels) {
  world::World w = testing::hallway();
  robot::SimWorld b(w);
  robot::RobotState a = robot::SimWorld(w).state();
  b.put_at_waypoint("migralgine", "pt4", world::Point2{5.25, 0.75});
  apply_world(a, world_changes(world_state(a), world_state(b.state())));
  ASSERT_TRUE(a.item("migralgine")->at.has_value());
  EXPECT_EQ(a.item("migralgine")->at->x, 5.25);
  EXPECT_EQ(a.item("migralgine")->at->y, 0.75);
  b.grip("migralgine");  // held: it lies nowhere
  apply_world(a, world_changes(world_state(a), world_state(b.state())));
  EXPECT_FALSE(a.item("migralgine")->at.has_value());
  // A peer that does not send it leaves it as it was; a malformed one is refused.
  apply_world(a, {{"item.migralgine", R"({"place":"waypoint","scene":"","waypoint":"pt1","missing":false})"}});
  EXPECT_FALSE(a.item("migralgine")->at.has_value());
  EXPECT_THROW(apply_world(a, {{"item.migralgine", R"({"place":"waypoint","scene":"","waypoint":"pt1","missing":false,"at":[1]})"}}),
               ProtocolError);
}

TEST(DoorSensor, Payloads) {
  EXPECT_EQ(decode_door("closed"), false);
  EXPECT_EQ(decode_door("OPEN\n"), true);
  EXPECT_EQ(decode_door(R"({"state": "closed"})"), false);
  EXPECT_EQ(decode_door("ajar"), std::nullopt);
  EXPECT_EQ(decode_door("{broken"), std::nullopt);
  Topics t{"home1"};
  EXPECT_EQ(t.door_of("home1/home/door/hall"), "hall");
  EXPECT_EQ(t.door_of("home1/home/door/hall/battery"), "");
  EXPECT_EQ(t.component_of("home1/base/tick", "tick"), "base");
  EXPECT_EQ(t.component_of("home2/base/tick", "tick"), "");
}

}  // namespace
}  // namespace midas::mqtt
