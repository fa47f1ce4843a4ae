#include "robot/sim_spec.hpp"

#include <algorithm>

namespace midas::robot {
namespace {

std::string listed(const std::vector<std::string>& v) {
  if (v.empty()) return "none";
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

bool has(const std::vector<std::string>& v, std::string_view s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

const std::vector<SimKind>& simulation_kinds() {
  static const std::vector<SimKind> kinds = {
      {"base", {"drive_to", "approach_item", "halt"}, {"halt"}, {"bumper_pressed", "bumper_released"}, {}},
      {"arm", {"move_to_pose", "reach_until_barrier", "push_door", "halt"}, {"halt"}, {}, {}},
      {"gripper", {"release", "grip", "grip_object"}, {}, {"taken"}, {}},
      {"camera", {"look_for"}, {}, {}, {}},
      {"display", {"show_line"}, {"show_line"}, {}, {}},
      {"door", {"swing_open", "swing_shut"}, {}, {}, {}},
      {"appliance", {"switch_on", "switch_off", "await_ready"}, {}, {"ready"}, {"ready_after_s"}},
      {"tray", {"load", "offer", "present"}, {}, {"taken"}, {"person_s"}},
      {"home", {}, {}, {}, {}},
      {"person", {}, {}, {}, {}},
  };
  return kinds;
}

const SimKind* simulation_kind(std::string_view name) {
  for (const SimKind& k : simulation_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

SimSpec sim_spec(const ComponentSpec& c, const RobotDescription& d) {
  SimSpec s;
  s.name = c.name;
  s.kind = c.simulation;
  for (const CommandSpec& cmd : c.commands) {
    SimCommand sc;
    sc.verb = cmd.verb;
    sc.by_word = cmd.simulates_by_word;
    if (sc.by_word.empty()) sc.behaviour = cmd.simulates.empty() ? cmd.verb : cmd.simulates;
    for (const CommandArg& a : cmd.args) {
      sc.fields[a.carries.empty() ? a.field : a.carries] = a.field;
      if (!sc.by_word.empty() && a.type.kind == ArgType::Kind::Word && sc.word_field.empty()) sc.word_field = a.field;
    }
    for (const std::string& answer : cmd.answers) {
      const EventSpec* e = d.event(answer);
      if (e && e->failure) {
        if (sc.failure.empty()) {
          sc.failure = answer;
          sc.observed = e->observes.field;
        }
      } else if (sc.success.empty()) {
        sc.success = answer;
      }
    }
    s.commands.push_back(std::move(sc));
  }
  for (const EventSpec& e : c.events)
    if (!e.simulates.empty()) s.events.emplace(e.simulates, e.name);
  // The home's door sensors: its events that observe a door and fail nothing.
  for (const EventSpec& e : c.events) {
    if (e.failure) continue;
    if (e.observes.kind == Observation::Kind::DoorClosed) s.events.emplace("door_closed", e.name);
    if (e.observes.kind == Observation::Kind::DoorOpen) s.events.emplace("door_opened", e.name);
  }
  for (const auto& [k, v] : c.settings) s.settings.emplace(k, v);
  return s;
}

const SimCommand& SimSpec::command(const Command& c) const {
  for (const SimCommand& sc : commands)
    if (sc.verb == c.verb) return sc;
  std::vector<std::string> verbs;
  for (const SimCommand& sc : commands) verbs.push_back(sc.verb);
  throw CommandError(name + ": unknown verb '" + c.verb + "' (known: " + listed(verbs) + ")");
}

const std::string& SimSpec::behaviour(const SimCommand& sc, const Command& c) const {
  if (sc.by_word.empty()) return sc.behaviour;
  const std::string& word = string_arg(c, sc.word_field);
  for (const auto& [w, b] : sc.by_word)
    if (w == word) return b;
  std::vector<std::string> words;
  for (const auto& [w, b] : sc.by_word) words.push_back(w);
  throw CommandError(name + "." + c.verb + ": unknown " + sc.word_field + " '" + word + "' (known: " + listed(words) + ")");
}

std::string SimSpec::field(const SimCommand& sc, std::string_view role) const {
  auto it = sc.fields.find(role);
  return it == sc.fields.end() ? std::string(role) : it->second;
}

const std::string& SimSpec::text(const Command& c, const SimCommand& sc, std::string_view role) const {
  return string_arg(c, field(sc, role));
}

std::int64_t SimSpec::integer(const Command& c, const SimCommand& sc, std::string_view role) const {
  return integer_arg(c, field(sc, role));
}

const SimCommand* SimSpec::of_behaviour(std::string_view b) const {
  for (const SimCommand& sc : commands) {
    if (sc.behaviour == b) return &sc;
    for (const auto& [w, wb] : sc.by_word)
      if (wb == b) return &sc;
  }
  return nullptr;
}

std::string SimSpec::event(std::string_view role) const {
  auto it = events.find(role);
  return it == events.end() ? std::string() : it->second;
}

double SimSpec::setting(std::string_view n, double fallback) const {
  auto it = settings.find(n);
  return it == settings.end() ? fallback : it->second;
}

Event SimSpec::success(const SimCommand& sc, Fields fields, std::uint64_t request) const {
  return {sc.success, std::move(fields), request};
}

Event SimSpec::failure(const SimCommand& sc, std::string reason, std::uint64_t request, Fields fields) const {
  fields["reason"] = std::move(reason);
  return {sc.failure, std::move(fields), request};
}

std::vector<Diagnostic> check_simulation(const RobotDescription& d) {
  std::vector<Diagnostic> out;
  std::vector<std::string> kind_names;
  for (const SimKind& k : simulation_kinds()) kind_names.push_back(k.name);
  for (const ComponentSpec& c : d.components) {
    const SimKind* kind = simulation_kind(c.simulation);
    if (!kind) {
      out.push_back({c.where, "component '" + c.name + "': " +
                                  (c.simulation.empty() ? "no simulation" : "simulation '" + c.simulation + "'") +
                                  " is none of the simulated components (" + listed(kind_names) + ")"});
      continue;
    }
    for (const CommandSpec& cmd : c.commands) {
      std::string what = "command " + c.name + "." + cmd.verb;
      std::vector<std::string> behaviours;
      if (cmd.simulates_by_word.empty()) {
        behaviours.push_back(cmd.simulates.empty() ? cmd.verb : cmd.simulates);
      } else {
        const CommandArg* word = nullptr;
        for (const CommandArg& a : cmd.args)
          if (!word && a.type.kind == ArgType::Kind::Word) word = &a;
        if (!word) out.push_back({cmd.where, what + ": simulates by word, but it has no word argument"});
        for (const auto& [w, b] : cmd.simulates_by_word) {
          behaviours.push_back(b);
          if (word && !word->type.one_of.empty() && !has(word->type.one_of, w))
            out.push_back({cmd.where, what + ": simulates names the word '" + w + "', which its argument " + word->param +
                                          " does not take (" + listed(word->type.one_of) + ")"});
        }
      }
      for (const std::string& b : behaviours) {
        if (!has(kind->behaviours, b)) {
          out.push_back({cmd.where, what + " simulates '" + b + "', which a " + kind->name + " does not do (it does: " +
                                        listed(kind->behaviours) + ")"});
          continue;
        }
        bool answered = !cmd.stop && !has(kind->answerless, b);
        if (!answered) continue;
        bool success = false, failure = false;
        for (const std::string& a : cmd.answers) {
          const EventSpec* e = d.event(a);
          (e && e->failure ? failure : success) = true;
        }
        if (!success || !failure)
          out.push_back({cmd.where, what + " (" + b + ") needs answers: a success event and a failure event (failure: true)"});
      }
    }
    for (const EventSpec& e : c.events)
      if (!e.simulates.empty() && !has(kind->events, e.simulates))
        out.push_back({e.where, "event '" + e.name + "' simulates '" + e.simulates + "', which a " + kind->name +
                                    " does not send (it sends: " + listed(kind->events) + ")"});
    for (const auto& [k, v] : c.settings)
      if (!has(kind->settings, k))
        out.push_back({c.where, "component '" + c.name + "': setting '" + k + "' is none of a " + kind->name + "'s (" +
                                    listed(kind->settings) + ")"});
  }
  return out;
}

}  // namespace midas::robot
