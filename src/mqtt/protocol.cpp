#include "mqtt/protocol.hpp"

#include <algorithm>
#include <cctype>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace midas::mqtt {
namespace {

using json = nlohmann::json;

std::string text_of(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// A SAX reader that builds nothing: it only follows the depth, and stops at the first level too
// deep (nlohmann's reader is iterative; what would recurse is the document built afterwards).
struct DepthCheck {
  int depth = 0;
  bool too_deep = false;
  bool enter() {
    if (++depth <= kMaxJsonDepth) return true;
    too_deep = true;
    return false;  // stops the reading
  }
  bool leave() {
    --depth;
    return true;
  }
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(json::number_integer_t) { return true; }
  bool number_unsigned(json::number_unsigned_t) { return true; }
  bool number_float(json::number_float_t, const json::string_t&) { return true; }
  bool string(json::string_t&) { return true; }
  bool binary(json::binary_t&) { return true; }
  bool start_object(std::size_t) { return enter(); }
  bool key(json::string_t&) { return true; }
  bool end_object() { return leave(); }
  bool start_array(std::size_t) { return enter(); }
  bool end_array() { return leave(); }
  bool parse_error(std::size_t, const std::string&, const json::exception&) { return false; }
};

// Any JSON value, within the limits.
json parse_value(std::string_view payload, std::string_view what) {
  check_json_limits(payload, what);
  json j = json::parse(payload.begin(), payload.end(), nullptr, false);
  if (j.is_discarded()) throw ProtocolError(std::string(what) + ": not JSON");
  return j;
}

json parse(std::string_view payload, std::string_view what) {
  json j = parse_value(payload, what);
  if (!j.is_object()) throw ProtocolError(std::string(what) + ": not a JSON object");
  return j;
}

template <class T>
T field(const json& j, const char* name, std::string_view what) {
  auto it = j.find(name);
  if (it == j.end()) throw ProtocolError(std::string(what) + ": no field '" + name + "'");
  // Integers must be JSON integers (a float's conversion could overflow), ids not negative.
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    bool ok = std::is_unsigned_v<T> ? it->is_number_unsigned() : it->is_number_integer();
    if (!ok) throw ProtocolError(std::string(what) + ": field '" + name + "' must be an integer" +
                                 (std::is_unsigned_v<T> ? " at least 0" : ""));
  }
  try {
    return it->get<T>();
  } catch (const json::exception&) {
    throw ProtocolError(std::string(what) + ": field '" + name + "' has the wrong type");
  }
}

json value_json(const robot::FieldValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

robot::Fields fields_of(const json& j, std::string_view what) {
  if (!j.is_object()) throw ProtocolError(std::string(what) + ": arguments or fields must be an object");
  robot::Fields out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const json& v = it.value();
    if (v.is_string()) out[it.key()] = v.get<std::string>();
    else if (v.is_boolean()) out[it.key()] = v.get<bool>();
    else if (v.is_number_integer()) out[it.key()] = v.get<std::int64_t>();
    else if (v.is_number_float()) out[it.key()] = v.get<double>();
    else throw ProtocolError(std::string(what) + ": field '" + it.key() + "' is not a string, number or boolean");
  }
  return out;
}

json fields_json(const robot::Fields& f) {
  json out = json::object();
  for (const auto& [k, v] : f) out[k] = value_json(v);
  return out;
}

json world_json(const WorldState& w) {
  json out = json::object();
  for (const auto& [k, v] : w) out[k] = parse_value(v, "world: key '" + k + "'");
  return out;
}

WorldState world_of(const json& j, std::string_view what) {
  if (!j.is_object()) throw ProtocolError(std::string(what) + ": 'world' must be an object");
  WorldState out;
  for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = text_of(it.value());
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

void check_json_limits(std::string_view payload, std::string_view what) {
  if (payload.size() > kMaxPayloadBytes)
    throw ProtocolError(std::string(what) + ": payload of " + std::to_string(payload.size()) + " bytes, more than the " +
                        std::to_string(kMaxPayloadBytes) + " allowed");
  DepthCheck check;
  if (json::sax_parse(payload.begin(), payload.end(), &check)) return;
  if (check.too_deep)
    throw ProtocolError(std::string(what) + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  throw ProtocolError(std::string(what) + ": not JSON");
}

std::string Topics::component_of(std::string_view topic, std::string_view leaf) const {
  if (!topic.starts_with(prefix) || topic.size() <= prefix.size() || topic[prefix.size()] != '/') return {};
  std::string_view rest = topic.substr(prefix.size() + 1);
  auto slash = rest.find('/');
  if (slash == std::string_view::npos || rest.substr(slash + 1) != leaf) return {};
  return std::string(rest.substr(0, slash));
}

std::string Topics::door_of(std::string_view topic) const {
  std::string stem = prefix + "/home/door/";
  if (!topic.starts_with(stem)) return {};
  std::string_view rest = topic.substr(stem.size());
  if (rest.empty() || rest.find('/') != std::string_view::npos) return {};
  return std::string(rest);
}

// --- World state

WorldState world_state(const robot::RobotState& w) {
  auto text = [](const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); };
  WorldState s;
  s["base.pose"] = text(json::array({w.pose.at.x, w.pose.at.y, w.pose.theta}));
  s["base.waypoint"] = text(w.waypoint);
  s["base.nearest_waypoint"] = text(w.nearest_waypoint);
  s["base.distance_m"] = text(w.distance_driven_m);
  s["arm.position"] = text(w.arm_position);
  s["arm.rotation"] = text(w.arm_rotation);
  s["arm.xyz"] = text(json::array({w.arm_xyz.x, w.arm_xyz.y, w.arm_xyz.z}));
  s["arm.between_jaws"] = text(w.between_jaws);
  s["gripper.open"] = text(w.gripper_open);
  s["gripper.held"] = text(w.held);
  for (const auto& [name, item] : w.items)
    s["item." + name] = text(json{{"place", std::string(robot::place_name(item.place))},
                                  {"scene", item.scene},
                                  {"waypoint", item.waypoint},
                                  {"missing", item.missing},
                                  {"at", item.at ? json::array({item.at->x, item.at->y}) : json(nullptr)}});
  for (const auto& [door, open] : w.doors) s["door." + door] = text(open);
  return s;
}

WorldState world_changes(const WorldState& before, const WorldState& after) {
  WorldState out;
  for (const auto& [k, v] : after) {
    auto it = before.find(k);
    if (it == before.end() || it->second != v) out[k] = v;
  }
  return out;
}

void apply_world(robot::RobotState& w, const WorldState& changes) {
  for (const auto& [key, text] : changes) {
    json v = parse_value(text, "world: key '" + key + "'");
    try {
      if (key == "base.pose") {
        w.pose = {{v.at(0).get<double>(), v.at(1).get<double>()}, v.at(2).get<double>()};
      } else if (key == "base.waypoint") {
        w.waypoint = v.get<std::string>();
      } else if (key == "base.nearest_waypoint") {
        w.nearest_waypoint = v.get<std::string>();
      } else if (key == "base.distance_m") {
        w.distance_driven_m = v.get<double>();
      } else if (key == "arm.position") {
        w.arm_position = v.get<std::string>();
      } else if (key == "arm.rotation") {
        w.arm_rotation = v.get<std::string>();
      } else if (key == "arm.xyz") {
        w.arm_xyz = {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
      } else if (key == "arm.between_jaws") {
        w.between_jaws = v.get<std::string>();
      } else if (key == "gripper.open") {
        w.gripper_open = v.get<bool>();
      } else if (key == "gripper.held") {
        w.held = v.get<std::string>();
      } else if (key.starts_with("item.")) {
        auto known = w.items.find(std::string_view(key).substr(5));
        if (known == w.items.end()) continue;
        robot::ItemState* item = &known->second;
        std::string place = v.at("place").get<std::string>();
        if (place == "scene") item->place = robot::ItemPlace::Scene;
        else if (place == "waypoint") item->place = robot::ItemPlace::Waypoint;
        else if (place == "held") item->place = robot::ItemPlace::Held;
        else if (place == "person") item->place = robot::ItemPlace::Person;
        else throw ProtocolError("world: item '" + key.substr(5) + "' has an unknown place '" + place + "'");
        item->scene = v.at("scene").get<std::string>();
        item->waypoint = v.at("waypoint").get<std::string>();
        item->missing = v.at("missing").get<bool>();
        // Where it lies (absent from a peer of an older version: left as it was).
        if (auto at = v.find("at"); at != v.end())
          item->at = at->is_null() ? std::nullopt
                                   : std::optional<world::Point2>(world::Point2{at->at(0).get<double>(), at->at(1).get<double>()});
      } else if (key.starts_with("door.")) {
        auto door = w.doors.find(std::string_view(key).substr(5));
        if (door == w.doors.end()) continue;
        door->second = v.get<bool>();
      }
    } catch (const json::exception&) {
      throw ProtocolError("world: key '" + key + "' has a malformed value " + text);
    }
  }
  if (!changes.empty()) ++w.revision;
}

std::string encode_world(const WorldState& w) { return world_json(w).dump(-1, ' ', false, json::error_handler_t::replace); }

// --- Messages

std::string encode(const CommandMessage& m) {
  return json{{"run", m.run}, {"id", m.command.request_id}, {"verb", m.command.verb}, {"args", fields_json(m.command.args)}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

CommandMessage decode_command(std::string_view payload, std::string_view component) {
  const char* what = "command";
  json j = parse(payload, what);
  CommandMessage m;
  m.run = field<std::uint64_t>(j, "run", what);
  m.command.component = std::string(component);
  m.command.request_id = field<std::uint64_t>(j, "id", what);
  m.command.verb = field<std::string>(j, "verb", what);
  if (j.contains("args")) m.command.args = fields_of(j["args"], what);
  return m;
}

std::string encode(const ReplyMessage& m) {
  json j{{"run", m.run}, {"id", m.id}, {"ok", m.ok}};
  if (!m.ok) j["error"] = m.error;
  if (!m.node.empty()) j["node"] = m.node;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

ReplyMessage decode_reply(std::string_view payload) {
  const char* what = "reply";
  json j = parse(payload, what);
  ReplyMessage m;
  m.run = field<std::uint64_t>(j, "run", what);
  m.id = field<std::uint64_t>(j, "id", what);
  m.ok = field<bool>(j, "ok", what);
  if (!m.ok) m.error = j.contains("error") ? field<std::string>(j, "error", what) : "refused";
  if (j.contains("node")) m.node = field<std::string>(j, "node", what);
  return m;
}

std::string encode(const ClockMessage& m) {
  json j{{"run", m.run}, {"tick", m.tick}, {"t_ns", m.t.count()}, {"world", world_json(m.world)}};
  if (m.full) j["full"] = true;
  if (m.awake) j["awake"] = *m.awake;
  if (m.steps) {
    j["from_ns"] = m.from.count();
    j["step_ns"] = m.step.count();
    j["steps"] = m.steps;
  }
  if (!m.home.empty()) j["home"] = world_json(m.home);
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

ClockMessage decode_clock(std::string_view payload) {
  const char* what = "clock";
  json j = parse(payload, what);
  ClockMessage m;
  m.run = field<std::uint64_t>(j, "run", what);
  m.tick = field<std::uint64_t>(j, "tick", what);
  m.t = robot::Duration(field<std::int64_t>(j, "t_ns", what));
  if (m.t.count() < 0) throw ProtocolError("clock: negative time");
  m.full = j.contains("full") && field<bool>(j, "full", what);
  if (j.contains("world")) m.world = world_of(j["world"], what);
  if (j.contains("awake")) {
    const json& a = j["awake"];
    if (!a.is_array()) throw ProtocolError("clock: 'awake' must be an array of component names");
    m.awake.emplace();
    for (const json& name : a) {
      if (!name.is_string()) throw ProtocolError("clock: 'awake' must be an array of component names");
      m.awake->push_back(name.get<std::string>());
    }
  }
  if (j.contains("steps")) {
    m.steps = field<std::uint64_t>(j, "steps", what);
    m.from = robot::Duration(field<std::int64_t>(j, "from_ns", what));
    m.step = robot::Duration(field<std::int64_t>(j, "step_ns", what));
    // The skipped ticks lie between the last tick sent and this one: a bound on the work a
    // message can ask for, as well as a check.
    if (m.steps == 0 || m.from.count() < 0 || m.step.count() <= 0 || m.steps > kMaxSkippedTicks ||
        m.from + m.step * static_cast<std::int64_t>(m.steps - 1) >= m.t)
      throw ProtocolError("clock: skipped ticks not before the tick's time");
  }
  if (j.contains("home")) m.home = world_of(j["home"], what);
  return m;
}

std::string encode(const TickMessage& m) {
  json events = json::array();
  for (const robot::Event& e : m.events) {
    json je{{"name", e.name}, {"fields", fields_json(e.fields)}};
    if (e.request_id) je["id"] = e.request_id;
    events.push_back(std::move(je));
  }
  json j{{"run", m.run}, {"tick", m.tick}, {"events", std::move(events)}, {"world", world_json(m.world)}};
  if (!m.node.empty()) j["node"] = m.node;
  j["busy"] = m.busy;
  if (m.quiet.count() > 0) j["quiet_ns"] = m.quiet.count();
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

TickMessage decode_tick(std::string_view payload) {
  const char* what = "tick";
  json j = parse(payload, what);
  TickMessage m;
  m.run = field<std::uint64_t>(j, "run", what);
  m.tick = field<std::uint64_t>(j, "tick", what);
  if (j.contains("events")) {
    const json& events = j["events"];
    if (!events.is_array()) throw ProtocolError("tick: 'events' must be an array");
    for (const json& je : events) {
      if (!je.is_object()) throw ProtocolError("tick: an event must be an object");
      robot::Event e;
      e.name = field<std::string>(je, "name", "tick event");
      if (e.name.empty()) throw ProtocolError("tick: an event has an empty name");
      if (je.contains("fields")) e.fields = fields_of(je["fields"], "tick event");
      if (je.contains("id")) e.request_id = field<std::uint64_t>(je, "id", "tick event");
      m.events.push_back(std::move(e));
    }
  }
  if (j.contains("world")) m.world = world_of(j["world"], what);
  if (j.contains("node")) m.node = field<std::string>(j, "node", what);
  if (j.contains("busy")) m.busy = field<bool>(j, "busy", what);
  if (j.contains("quiet_ns")) {
    m.quiet = robot::Duration(field<std::int64_t>(j, "quiet_ns", what));
    if (m.quiet.count() < 0) throw ProtocolError("tick: negative quiet_ns");
  }
  return m;
}

std::string encode(const ExecutorState& m) {
  return json{{"run", m.run}, {"active", m.active}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

ExecutorState decode_executor(std::string_view payload) {
  const char* what = "executor";
  json j = parse(payload, what);
  return {field<std::uint64_t>(j, "run", what), field<bool>(j, "active", what)};
}

std::string encode(const ProbeMessage& m) {
  return json{{"node", m.node}, {"serving", m.serving}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

ProbeMessage decode_probe(std::string_view payload) {
  const char* what = "probe";
  json j = parse(payload, what);
  ProbeMessage m{field<std::string>(j, "node", what), field<bool>(j, "serving", what)};
  if (m.node.empty()) throw ProtocolError("probe: empty node");
  return m;
}

std::optional<bool> decode_door(std::string_view payload) {
  if (payload.size() > kMaxPayloadBytes) return std::nullopt;
  std::string text = lower(payload);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  if (!text.empty() && text.front() == '{') {
    json j;
    try {
      j = parse(text, "door");
    } catch (const ProtocolError&) {
      return std::nullopt;
    }
    if (!j.contains("state") || !j["state"].is_string()) return std::nullopt;
    text = j["state"].get<std::string>();
  }
  if (text == "open") return true;
  if (text == "closed") return false;
  return std::nullopt;
}

}  // namespace midas::mqtt
