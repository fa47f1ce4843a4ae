#pragma once
// The messages between the executor's side (RemoteRobot) and the component processes
// (ComponentNode), as JSON text; docs/mqtt.md is their reference. Every decoder throws
// ProtocolError for a malformed payload, which the receiver logs and drops. A payload larger than
// kMaxPayloadBytes or nested deeper than kMaxJsonDepth is refused before any document is built:
// anyone who can publish on the broker can send one, and a document 100,000 levels deep would
// overflow the stack of whatever walks it recursively.
//
//   <prefix>/<component>/command       executor -> component   {"run","id","verb","args"}
//   <prefix>/<component>/reply         component -> executor   {"run","id","ok"[,"error"]}
//   <prefix>/clock                     executor -> components  {"run","tick","t_ns","world"[,"full"]}
//   <prefix>/<component>/tick          component -> executor   {"run","tick","events","world"}
//   <prefix>/<component>/availability  retained "online" | "offline" (the last will)
//   <prefix>/<component>/probe         component -> component  {"node","serving"}: another copy?
//   <prefix>/executor                  retained: {"run","active"} of the run that owns the components
//   <prefix>/world                     retained: the world's state at the end of a run
//   <prefix>/home/door/<door>          a door sensor: "open" | "closed" (or {"state": ...})
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "robot/component.hpp"
#include "robot/robot_state.hpp"

namespace midas::mqtt {

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The largest payload decoded (a whole world state of a few thousand items fits), and the
// deepest nesting of arrays and objects (the messages nest four levels: tick, events, event,
// fields; a world value two more).
inline constexpr std::size_t kMaxPayloadBytes = 1 << 20;
inline constexpr int kMaxJsonDepth = 16;
// The most executor ticks one clock message may carry as skipped (2.8 hours of 10 ms ticks): the
// executor's side sends a tick at least that often, and a component refuses more.
inline constexpr std::uint64_t kMaxSkippedTicks = 1'000'000;

// Checks a payload against those limits without building it. Throws ProtocolError saying which
// (`what`: "clock: payload of 2000000 bytes, more than the 1048576 allowed"); also for text that
// is not JSON ("clock: not JSON").
void check_json_limits(std::string_view payload, std::string_view what);

struct Topics {
  std::string prefix = "midas";
  std::string command(std::string_view c) const { return prefix + "/" + std::string(c) + "/command"; }
  std::string reply(std::string_view c) const { return prefix + "/" + std::string(c) + "/reply"; }
  std::string tick(std::string_view c) const { return prefix + "/" + std::string(c) + "/tick"; }
  std::string availability(std::string_view c) const { return prefix + "/" + std::string(c) + "/availability"; }
  std::string probe(std::string_view c) const { return prefix + "/" + std::string(c) + "/probe"; }
  std::string clock() const { return prefix + "/clock"; }
  std::string executor() const { return prefix + "/executor"; }
  std::string world() const { return prefix + "/world"; }
  std::string door(std::string_view d) const { return prefix + "/home/door/" + std::string(d); }
  // "midas/base/reply" -> "base" when the topic is <prefix>/<component>/<leaf>; empty otherwise.
  std::string component_of(std::string_view topic, std::string_view leaf) const;
  // "midas/home/door/hall" -> "hall"; empty when not a door topic.
  std::string door_of(std::string_view topic) const;
};

// The world's changing state as flat keys ("base.waypoint", "item.<name>", "door.<name>", ...)
// with JSON-text values, so that a change is the set of keys whose value changed.
using WorldState = std::map<std::string, std::string, std::less<>>;
WorldState world_state(const robot::RobotState& w);
WorldState world_changes(const WorldState& before, const WorldState& after);
// Sets the keys given; unknown items or doors are ignored (ProtocolError for a malformed value).
void apply_world(robot::RobotState& w, const WorldState& changes);

// The command that makes a component belong to a run (request id 0): a component serves the
// commands and ticks of the run that claimed it, and refuses a claim while another run that is
// still active owns it (docs/mqtt.md, "One run at a time").
inline constexpr const char* kClaimVerb = "claim";

struct CommandMessage {
  std::uint64_t run = 0;
  robot::Command command;  // its component comes from the topic
};
struct ReplyMessage {
  std::uint64_t run = 0;
  std::uint64_t id = 0;
  bool ok = true;
  std::string error;
  std::string node;  // which copy of the component answers (drawn at its start); may be absent
};
struct ClockMessage {
  std::uint64_t run = 0;
  std::uint64_t tick = 0;
  robot::Duration t{0};
  bool full = false;  // `world` is the whole state, not only what changed
  WorldState world;   // what the other components changed since the last tick sent
  // The components that advance and answer this tick (the others are idle: no command in
  // progress); absent: every one.
  std::optional<std::vector<std::string>> awake;
  // The executor's ticks skipped since the last one sent, while every awake component said it
  // would be quiet: the awake components are advanced at from, from + step, ... (`steps` times)
  // before `t`, as in process.
  robot::Duration from{0};
  robot::Duration step{0};
  std::uint64_t steps = 0;
  WorldState home;  // what the home's devices changed at `t` (a door sensor): applied just before `t`
};
struct TickMessage {
  std::uint64_t run = 0;
  std::uint64_t tick = 0;
  std::vector<robot::Event> events;  // in the order emitted
  WorldState world;                  // what the component changed in this tick
  std::string node;
  bool busy = true;                  // it needs the next ticks (a command in progress)
  // It will emit nothing before this time unless commanded or the world changes
  // (robot::Component::quiet_until); 0: it may at the next tick.
  robot::Duration quiet{0};
};
// The run that owns the components, retained on <prefix>/executor; `active` false when it ended
// (also the executor's last will), so that another run may claim them.
struct ExecutorState {
  std::uint64_t run = 0;
  bool active = false;
};
// A component about to serve asks whether another copy of it is there; copies that serve, or are
// about to, answer with their own.
struct ProbeMessage {
  std::string node;
  bool serving = false;
};

std::string encode(const CommandMessage& m);
std::string encode(const ReplyMessage& m);
std::string encode(const ClockMessage& m);
std::string encode(const TickMessage& m);
std::string encode(const ExecutorState& m);
std::string encode(const ProbeMessage& m);
ExecutorState decode_executor(std::string_view payload);
ProbeMessage decode_probe(std::string_view payload);
CommandMessage decode_command(std::string_view payload, std::string_view component);
ReplyMessage decode_reply(std::string_view payload);
ClockMessage decode_clock(std::string_view payload);
TickMessage decode_tick(std::string_view payload);
std::string encode_world(const WorldState& w);

// A door sensor's payload: true for open, false for closed, nullopt for anything else.
std::optional<bool> decode_door(std::string_view payload);

}  // namespace midas::mqtt
