#include "robot/description.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "common/yaml_reader.hpp"

namespace midas::robot {
namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

bool is_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

class DescriptionReader {
 public:
  DescriptionReader(std::string_view text, const std::string& file) : yaml_(text, file) {}

  RobotDescription read() {
    RobotDescription d;
    d.file = yaml_.file();
    const yaml::Node& root = yaml_.root();
    if (!root.is_map()) {
      yaml_.report(root, "a robot description is a YAML mapping with 'name' and 'components'");
      yaml_.finish();
    }
    yaml_.keys(root, {"name", "emergency_event", "display", "return_to_pose", "components"}, "the robot description");
    d.name = yaml_.text(root["name"], "name").value_or("");
    if (d.name.empty()) yaml_.report(root, "the robot description has no 'name'");
    d.emergency_event = yaml_.text(root["emergency_event"], "emergency_event").value_or("");
    d.display = yaml_.text(root["display"], "display").value_or("");
    return_to_pose(root["return_to_pose"], d);
    const yaml::Node& components = root["components"];
    if (!components) yaml_.report(root, "the robot description has no 'components'");
    else if (yaml_.mapping(components, "components"))
      for (auto it = components.entries().begin(); it != components.entries().end(); ++it) d.components.push_back(component(it->first, it->second));
    cross_check(d, root);
    yaml_.finish();
    return d;
  }

 private:
  ComponentSpec component(const yaml::Node& key, const yaml::Node& body) {
    ComponentSpec c;
    c.name = key.scalar();
    c.where = yaml_.at(key);
    if (!is_name(c.name)) yaml_.report(key, "component name " + quoted(c.name) + " is not a plain name");
    if (!yaml_.mapping(body, "component " + quoted(c.name))) return c;
    yaml_.keys(body, {"simulation", "settings", "commands", "events", "latches"}, "component " + quoted(c.name));
    c.simulation = yaml_.text(body["simulation"], "simulation").value_or("");
    if (yaml_.mapping(body["settings"], "settings"))
      for (auto it = body["settings"].entries().begin(); it != body["settings"].entries().end(); ++it)
        if (auto v = yaml_.number(it->second, "setting " + it->first.scalar())) c.settings.emplace_back(it->first.scalar(), *v);
    if (yaml_.mapping(body["commands"], "commands"))
      for (auto it = body["commands"].entries().begin(); it != body["commands"].entries().end(); ++it)
        c.commands.push_back(command(c, it->first, it->second));
    if (yaml_.mapping(body["events"], "events"))
      for (auto it = body["events"].entries().begin(); it != body["events"].entries().end(); ++it)
        c.events.push_back(event(it->first, it->second));
    if (yaml_.mapping(body["latches"], "latches"))
      for (auto it = body["latches"].entries().begin(); it != body["latches"].entries().end(); ++it)
        c.latches.push_back(latch(it->first, it->second));
    return c;
  }

  CommandSpec command(const ComponentSpec& c, const yaml::Node& key, const yaml::Node& body) {
    CommandSpec cmd;
    cmd.verb = key.scalar();
    cmd.where = yaml_.at(key);
    std::string what = "command " + c.name + "." + cmd.verb;
    if (!is_name(cmd.verb)) yaml_.report(key, what + ": the verb is not a plain name");
    if (!yaml_.mapping(body, what)) return cmd;
    yaml_.keys(body, {"handler", "summary", "args", "answers", "stop", "drives_to", "simulates"}, what);
    if (const yaml::Node& sim = body["simulates"]; sim && sim.is_map()) {
      for (auto it = sim.entries().begin(); it != sim.entries().end(); ++it)
        if (auto b = yaml_.text(it->second, "simulates")) cmd.simulates_by_word.emplace_back(it->first.scalar(), *b);
    } else {
      cmd.simulates = yaml_.text(sim, "simulates").value_or("");
    }
    cmd.handler = yaml_.text(body["handler"], "handler").value_or("");
    cmd.summary = yaml_.text(body["summary"], "summary").value_or("");
    cmd.stop = yaml_.boolean(body["stop"], "stop").value_or(false);
    cmd.drives_to = yaml_.text(body["drives_to"], "drives_to").value_or("");
    for (const yaml::Node& a : yaml_.scalars(body["answers"], "answers")) {
      cmd.answers.push_back(a.scalar());
      answer_marks_.push_back({a.scalar(), yaml_.at(a)});
    }
    if (cmd.stop && !cmd.answers.empty()) yaml_.report(body["answers"], what + " stops at once: it has no answers");
    const yaml::Node& args = body["args"];
    if (args && !args.is_sequence()) {
      yaml_.report(args, what + ": args is a list of {param, field, type}");
    } else if (args) {
      for (const yaml::Node& a : args.items()) cmd.args.push_back(arg(a, what));
    }
    for (std::size_t i = 0; i < cmd.args.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        if (cmd.args[i].param == cmd.args[j].param)
          yaml_.report(cmd.args[i].where, what + ": parameter " + quoted(cmd.args[i].param) + " is given twice");
        else if (cmd.args[i].field == cmd.args[j].field)
          yaml_.report(cmd.args[i].where, what + ": field " + quoted(cmd.args[i].field) + " is given twice");
      }
    if (!cmd.drives_to.empty() &&
        std::none_of(cmd.args.begin(), cmd.args.end(), [&](const CommandArg& a) { return a.field == cmd.drives_to; }))
      yaml_.report(body["drives_to"], what + ": drives_to names " + quoted(cmd.drives_to) + ", which is none of its fields");
    return cmd;
  }

  CommandArg arg(const yaml::Node& n, const std::string& what) {
    CommandArg a;
    a.where = yaml_.at(n);
    if (!n.is_map()) {
      yaml_.report(n, what + ": an argument is {param: Name, field: name, type: TYPE} or {..., one_of: [WORD, ...]}");
      return a;
    }
    yaml_.keys(n, {"param", "field", "carries", "type", "one_of"}, what + "'s argument");
    a.param = yaml_.text(n["param"], "param").value_or("");
    a.field = yaml_.text(n["field"], "field").value_or(a.param);
    a.carries = yaml_.text(n["carries"], "carries").value_or(a.field);
    if (a.param.empty()) yaml_.report(n, what + ": an argument without 'param' (the handler's parameter name)");
    std::string type = yaml_.text(n["type"], "type").value_or("");
    if (n["one_of"]) {
      a.type.kind = ArgType::Kind::Word;
      for (const yaml::Node& w : yaml_.scalars(n["one_of"], "one_of")) a.type.one_of.push_back(w.scalar());
      if (!type.empty() && type != "word") yaml_.report(n["type"], what + ": an argument with one_of is a word");
      if (a.type.one_of.empty()) yaml_.report(n["one_of"], what + ": one_of lists no word");
    } else if (type.empty()) {
      yaml_.report(n, what + ": argument " + quoted(a.param) + " has no type");
    } else if (type == "integer") {
      a.type.kind = ArgType::Kind::Integer;
    } else if (type == "boolean") {
      a.type.kind = ArgType::Kind::Boolean;
    } else if (type == "text") {
      a.type.kind = ArgType::Kind::Text;
    } else if (type == "word") {
      a.type.kind = ArgType::Kind::Word;
    } else {
      // A PDDL type (case-insensitive, as PDDL names are): `midas robot check` checks it against the domain.
      a.type.kind = ArgType::Kind::Object;
      a.type.pddl_type = type;
      std::transform(a.type.pddl_type.begin(), a.type.pddl_type.end(), a.type.pddl_type.begin(),
                     [](unsigned char ch) { return std::tolower(ch); });
    }
    return a;
  }

  EventSpec event(const yaml::Node& key, const yaml::Node& body) {
    EventSpec e;
    e.name = key.scalar();
    e.where = yaml_.at(key);
    std::string what = "event " + quoted(e.name);
    if (!is_name(e.name)) yaml_.report(key, what + ": not a plain name");
    if (!body || body.is_null()) return e;
    if (!yaml_.mapping(body, what)) return e;
    yaml_.keys(body, {"summary", "failure", "observes", "simulates"}, what);
    e.summary = yaml_.text(body["summary"], "summary").value_or("");
    e.simulates = yaml_.text(body["simulates"], "simulates").value_or("");
    e.failure = yaml_.boolean(body["failure"], "failure").value_or(false);
    const yaml::Node& obs = body["observes"];
    if (!obs) return e;
    static const std::map<std::string, Observation::Kind, std::less<>> kinds = {
        {"door_closed", Observation::Kind::DoorClosed},
        {"door_open", Observation::Kind::DoorOpen},
        {"door_stuck", Observation::Kind::DoorStuck},
        {"item_not_found", Observation::Kind::ItemNotFound},
        {"retry", Observation::Kind::Retry}};
    auto kind_of = [&](const yaml::Node& k) -> std::optional<Observation::Kind> {
      auto it = kinds.find(k.scalar());
      if (it != kinds.end()) return it->second;
      yaml_.report(k, what + ": observes " + quoted(k.scalar()) +
                          " is none of door_closed, door_open, door_stuck, item_not_found (each with the event's field) or retry");
      return std::nullopt;
    };
    if (obs.is_scalar()) {
      if (auto k = kind_of(obs)) {
        e.observes.kind = *k;
        if (*k != Observation::Kind::Retry) yaml_.report(obs, what + ": observes " + obs.scalar() + " needs the field that names the door or item ({" + obs.scalar() + ": FIELD})");
      }
    } else if (obs.is_map() && obs.size() == 1) {
      auto it = obs.entries().begin();
      if (auto k = kind_of(it->first)) {
        e.observes.kind = *k;
        e.observes.field = yaml_.text(it->second, "the observed field").value_or("");
      }
    } else {
      yaml_.report(obs, what + ": observes is one {KIND: FIELD} or retry");
    }
    return e;
  }

  LatchSpec latch(const yaml::Node& key, const yaml::Node& body) {
    LatchSpec l;
    l.handler = key.scalar();
    l.where = yaml_.at(key);
    std::string what = "latch " + quoted(l.handler);
    if (!yaml_.mapping(body, what)) return l;
    yaml_.keys(body, {"set_by", "reset_by", "summary"}, what);
    l.set_by = yaml_.text(body["set_by"], "set_by").value_or("");
    l.reset_by = yaml_.text(body["reset_by"], "reset_by").value_or("");
    l.summary = yaml_.text(body["summary"], "summary").value_or("");
    if (l.set_by.empty()) yaml_.report(body, what + " has no set_by event");
    if (!l.set_by.empty()) answer_marks_.push_back({l.set_by, yaml_.at(body["set_by"])});
    if (!l.reset_by.empty()) answer_marks_.push_back({l.reset_by, yaml_.at(body["reset_by"])});
    return l;
  }

  void return_to_pose(const yaml::Node& n, RobotDescription& d) {
    if (!yaml_.mapping(n, "return_to_pose")) return;
    yaml_.keys(n, {"component", "verb", "fields"}, "return_to_pose");
    RobotDescription::FixedCommand& c = d.return_to_pose;
    c.where = yaml_.at(n);
    c.component = yaml_.text(n["component"], "component").value_or("");
    c.verb = yaml_.text(n["verb"], "verb").value_or("");
    if (c.component.empty() || c.verb.empty()) yaml_.report(n, "return_to_pose needs a component and a verb");
    if (yaml_.mapping(n["fields"], "fields"))
      for (auto it = n["fields"].entries().begin(); it != n["fields"].entries().end(); ++it)
        if (auto v = yaml_.text(it->second, "a field's value")) c.fields.emplace_back(it->first.scalar(), *v);
  }

  // What only the whole description shows: handlers named twice, answers no component sends.
  void cross_check(const RobotDescription& d, const yaml::Node& root) {
    std::map<std::string, SourceLocation> handlers;
    auto claim = [&](const std::string& h, const SourceLocation& where) {
      if (h.empty()) return;
      auto [it, fresh] = handlers.emplace(h, where);
      if (!fresh)
        yaml_.report(where, "handler " + quoted(h) + " is sent by two commands (the first at line " +
                                std::to_string(it->second.line) + ")");
    };
    for (const ComponentSpec& c : d.components) {
      for (const CommandSpec& cmd : c.commands) claim(cmd.handler, cmd.where);
      for (const LatchSpec& l : c.latches) claim(l.handler, l.where);
    }
    for (const auto& [name, where] : answer_marks_)
      if (!d.event(name)) yaml_.report(where, "event " + quoted(name) + " is sent by no component of the description");
    if (!d.emergency_event.empty() && !d.event(d.emergency_event))
      yaml_.report(root["emergency_event"], "the emergency event " + quoted(d.emergency_event) + " is sent by no component");
    if (!d.return_to_pose.component.empty()) {
      const ComponentSpec* c = d.component(d.return_to_pose.component);
      if (!c) yaml_.report(d.return_to_pose.where, "return_to_pose names the component " + quoted(d.return_to_pose.component) + ", which is none");
      else if (!c->command(d.return_to_pose.verb))
        yaml_.report(d.return_to_pose.where, "return_to_pose: " + c->name + " has no command " + quoted(d.return_to_pose.verb));
    }
    if (!d.display.empty() && !d.component(d.display))
      yaml_.report(root["display"], "display names " + quoted(d.display) + ", which is no component");
  }

  YamlReader yaml_;
  std::vector<std::pair<std::string, SourceLocation>> answer_marks_;
};

}  // namespace

std::string ArgType::text() const {
  switch (kind) {
    case Kind::Object: return pddl_type;
    case Kind::Integer: return "integer";
    case Kind::Boolean: return "boolean";
    case Kind::Text: return "text";
    case Kind::Word: {
      if (one_of.empty()) return "word";
      std::string out = "one of ";
      for (std::size_t i = 0; i < one_of.size(); ++i) out += (i ? ", " : "") + one_of[i];
      return out;
    }
  }
  return "";
}

const CommandSpec* ComponentSpec::command(std::string_view verb) const {
  for (const CommandSpec& c : commands)
    if (c.verb == verb) return &c;
  return nullptr;
}

const ComponentSpec* RobotDescription::component(std::string_view name) const {
  for (const ComponentSpec& c : components)
    if (c.name == name) return &c;
  return nullptr;
}

const CommandSpec* RobotDescription::command_of_handler(std::string_view handler, const ComponentSpec** component) const {
  for (const ComponentSpec& c : components)
    for (const CommandSpec& cmd : c.commands)
      if (!cmd.handler.empty() && cmd.handler == handler) {
        if (component) *component = &c;
        return &cmd;
      }
  return nullptr;
}

const ComponentSpec* RobotDescription::drive_component() const {
  for (const ComponentSpec& c : components)
    for (const CommandSpec& cmd : c.commands)
      if (!cmd.drives_to.empty()) return &c;
  return nullptr;
}

const LatchSpec* RobotDescription::latch(std::string_view handler) const {
  for (const ComponentSpec& c : components)
    for (const LatchSpec& l : c.latches)
      if (l.handler == handler) return &l;
  return nullptr;
}

const EventSpec* RobotDescription::event(std::string_view name) const {
  for (const ComponentSpec& c : components)
    for (const EventSpec& e : c.events)
      if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> RobotDescription::handler_names() const {
  std::set<std::string> out;
  for (const ComponentSpec& c : components) {
    for (const CommandSpec& cmd : c.commands)
      if (!cmd.handler.empty()) out.insert(cmd.handler);
    for (const LatchSpec& l : c.latches) out.insert(l.handler);
  }
  return {out.begin(), out.end()};
}

RobotDescription read_robot_description(std::string_view text, const std::string& file) {
  return DescriptionReader(text, file).read();
}

}  // namespace midas::robot
