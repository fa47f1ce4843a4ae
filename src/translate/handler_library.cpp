#include "translate/handler_library.hpp"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <set>


#include "common/yaml_reader.hpp"
#include "scenario/check.hpp"
#include "scenario/handler_call.hpp"
#include "scenario/source_text.hpp"
#include "scenario/values.hpp"

namespace midas::translate {
namespace {

using scenario::HandlerCall;
using scenario::Trigger;

std::string quoted(std::string_view s) { return std::string(1, '\'').append(s).append(1, '\''); }

bool is_event_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) return false;
  return true;
}


class LibraryReader {
 public:
  // Parses the text at once: a YAML syntax error throws InputError here.
  LibraryReader(std::string_view text, const std::string& file) : file_(file), yaml_(text, file) {}

  HandlerLibrary read() {
    HandlerLibrary lib;
    lib.file = file_;
    const yaml::Node& root = yaml_.root();  // const: looking a key up must never add it
    if (!root.is_map()) yaml_.fail(at(root), "a handler library is a YAML mapping with an 'operators' key");
    keys(root, {"domain", "scenario", "sequence", "agent", "constants", "variables", "emergency", "completed", "failed",
                "operators"},
         "the library");
    lib.domain = text(root["domain"], "domain").value_or("");
    lib.scenario_name = text(root["scenario"], "scenario").value_or("");
    if (root["sequence"]) lib.sequence = text(root["sequence"], "sequence").value_or(lib.sequence);
    agent(root["agent"], lib);
    variables(root["constants"], true, lib);
    variables(root["variables"], false, lib);
    if (root["emergency"]) lib.emergency = block(root["emergency"], "emergency");
    if (root["completed"]) lib.completed = block(root["completed"], "completed");
    if (root["failed"]) lib.failed = block(root["failed"], "failed");
    const yaml::Node& ops = root["operators"];
    if (!ops) {
      report(at(root), "the library has no 'operators' mapping");
    } else if (!ops.is_map()) {
      report(at(ops), "'operators' maps each operator name to its handlers");
    } else {
      for (auto it = ops.entries().begin(); it != ops.entries().end(); ++it) {
        auto name = text(it->first, "an operator name");
        if (!name) continue;
        std::string lower = *name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        if (auto* first = lib.find(lower)) {
          report(at(it->first), "operator " + quoted(lower) + " is described twice (the first at line " +
                                    std::to_string(first->where.line) + ")");
          continue;
        }
        lib.operators.push_back(operator_handlers(lower, it->first, it->second));
      }
    }
    yaml_.finish();
    return lib;
  }

 private:
  // Reporting, locations and the keys of a mapping: the YAML helper's (common/yaml_reader.hpp).
  void report(const SourceLocation& where, std::string message) { yaml_.report(where, std::move(message)); }
  SourceLocation at(const yaml::Node& n) const { return yaml_.at(n); }
  void keys(const yaml::Node& map, std::initializer_list<const char*> allowed, const std::string& where) {
    yaml_.keys(map, allowed, where);
  }

  std::optional<std::string> text(const yaml::Node& n, const std::string& what) {
    if (!n) return std::nullopt;
    if (!n.is_scalar()) {
      report(at(n), what + " should be a single value");
      return std::nullopt;
    }
    return n.scalar();
  }

  // A list of scalars, or one scalar standing for a list of one.
  std::vector<yaml::Node> items(const yaml::Node& n, const std::string& what) {
    std::vector<yaml::Node> out;
    if (!n || n.is_null()) return out;
    if (n.is_scalar()) {
      out.push_back(n);
    } else if (n.is_sequence()) {
      for (const auto& item : n.items()) {
        if (item.is_scalar()) out.push_back(item);
        else report(at(item), what + ": each item is one line of text");
      }
    } else {
      report(at(n), what + " should be a list");
    }
    return out;
  }

  std::optional<HandlerCall> call(const yaml::Node& n, const std::vector<std::string>* params) {
    SourceLocation where = at(n);
    // A quoted scalar's text starts one column after its mark.
    if (n.quoted()) ++where.column;
    try {
      HandlerCall c = scenario::parse_handler_call_at(n.scalar(), where, scenario::CallSyntax{params != nullptr});
      if (params) {
        for (const auto& a : c.args) {
          if (a.kind != scenario::Argument::Kind::Word || a.text.empty() || a.text[0] != '?') continue;
          if (std::find(params->begin(), params->end(), a.text) == params->end())
            report(c.where, a.text + " in " + c.handler + "(" + a.name + "=...) is not a parameter of the operator" +
                                (params->empty() ? " (it has none)" : ""));
        }
      }
      return c;
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) report(d.where, d.message);
      return std::nullopt;
    }
  }

  std::vector<HandlerCall> calls(const yaml::Node& n, const std::string& what, const std::vector<std::string>* params) {
    std::vector<HandlerCall> out;
    for (const auto& item : items(n, what))
      if (auto c = call(item, params)) out.push_back(std::move(*c));
    return out;
  }

  void agent(const yaml::Node& n, HandlerLibrary& lib) {
    if (!n) return;
    if (n.is_scalar()) {
      lib.agent = n.scalar();
      return;
    }
    if (!n.is_map()) {
      report(at(n), "agent is a name, or a mapping with name and priority");
      return;
    }
    keys(n, {"name", "priority"}, "agent");
    lib.agent = text(n["name"], "agent name").value_or(lib.agent);
    if (auto p = text(n["priority"], "agent priority")) {
      auto v = scenario::parse_integer(*p);
      if (!v || *v < -1000000 || *v > 1000000) report(at(n["priority"]), "agent priority " + quoted(*p) + " is not an integer");
      else lib.agent_priority = static_cast<int>(*v);
    }
  }

  void variables(const yaml::Node& n, bool constant, HandlerLibrary& lib) {
    if (!n) return;
    const char* what = constant ? "constants" : "variables";
    if (!n.is_sequence()) {
      report(at(n), std::string(what) + " is a list of {name, type, contents}");
      return;
    }
    for (const auto& item : n.items()) {
      if (!item.is_map()) {
        report(at(item), std::string("each of ") + what + " is a mapping {name, type, contents}");
        continue;
      }
      keys(item, {"name", "type", "contents"}, std::string("one of the ") + what);
      scenario::Variable v;
      v.constant = constant;
      v.where = at(item);
      auto name = text(item["name"], "name");
      if (!name) {
        report(at(item), std::string(constant ? "a constant" : "a variable") + " needs a name");
        continue;
      }
      v.name = *name;
      std::string label = std::string(constant ? "constant " : "variable ") + quoted(v.name);
      auto type = text(item["type"], "type");
      if (!type) {
        report(at(item), label + " needs a type (integer, boolean, string or vector)");
        continue;
      }
      auto t = scenario::parse_type_name(*type);
      if (!t) {
        report(at(item["type"]), "unknown type " + quoted(*type) + " of " + label +
                                     " (expected integer, boolean, string or vector)");
        continue;
      }
      v.type = *t;
      v.initial = scenario::default_value(v.type);
      const yaml::Node& contents = item["contents"];
      if (!contents) {
        if (constant) report(at(item), label + " needs contents");
      } else if (contents.is_sequence() && v.type == scenario::ValueType::Vector) {
        scenario::Vector vec;
        for (const auto& x : contents.items()) {
          auto d = x.is_scalar() ? scenario::parse_decimal(x.scalar()) : std::nullopt;
          if (!d) report(at(x), "an element of vector " + label + " is not a number");
          else vec.push_back(*d);
        }
        v.initial = std::move(vec);
      } else if (!contents.is_scalar()) {
        report(at(contents), "the contents of " + label + " should be a single value");
      } else {
        std::string why;
        auto value = scenario::parse_contents(contents.scalar(), v.type, why);
        if (!value) report(at(contents), "the contents of " + label + " do not fit its type " +
                                             std::string(scenario::type_name(v.type)) + ": " + why);
        else v.initial = std::move(*value);
      }
      if (std::any_of(lib.variables.begin(), lib.variables.end(), [&](const auto& o) { return o.name == v.name; }))
        report(v.where, "two constants or variables named " + quoted(v.name));
      lib.variables.push_back(std::move(v));
    }
  }

  StateBlock block(const yaml::Node& n, const std::string& name) {
    StateBlock b;
    if (!n.is_map()) {
      report(at(n), name + " is a mapping with on_entry, on_do, on_exit and triggers");
      return b;
    }
    keys(n, {"on_entry", "on_do", "on_exit", "triggers"}, name);
    b.on_entry = calls(n["on_entry"], name + ".on_entry", nullptr);
    b.on_do = calls(n["on_do"], name + ".on_do", nullptr);
    b.on_exit = calls(n["on_exit"], name + ".on_exit", nullptr);
    const yaml::Node& triggers = n["triggers"];
    if (!triggers) return b;
    if (!triggers.is_sequence()) {
      report(at(triggers), name + ".triggers is a list of {event or condition, actions, next_state}");
      return b;
    }
    for (const auto& t : triggers.items()) {
      if (!t.is_map()) {
        report(at(t), "each of " + name + ".triggers is a mapping {event or condition, actions, next_state}");
        continue;
      }
      keys(t, {"event", "condition", "actions", "next_state", "note"}, name + ".triggers");
      Trigger tr;
      tr.where = at(t);
      if (t["event"] && t["condition"]) {
        report(at(t), "a trigger has an event or a condition, not both");
        continue;
      }
      if (t["event"]) {
        tr.kind = Trigger::Kind::Event;
        tr.event = text(t["event"], "event").value_or("");
        if (!is_event_name(tr.event)) report(at(t["event"]), "event name " + quoted(tr.event) + " is not a name");
      } else if (t["condition"]) {
        tr.kind = Trigger::Kind::Condition;
        if (!t["condition"].is_scalar()) {
          report(at(t["condition"]), "condition is one handler call");
          continue;
        }
        auto c = call(t["condition"], nullptr);
        if (!c) continue;
        tr.condition = std::move(*c);
      } else {
        report(at(t), "a trigger needs an event or a condition");
        continue;
      }
      tr.actions = calls(t["actions"], name + ".triggers.actions", nullptr);
      tr.note = text(t["note"], "note").value_or("");
      if (auto next = text(t["next_state"], "next_state")) {
        if (*next != kCompletedState && *next != kFailedState)
          report(at(t["next_state"]), "next_state " + quoted(*next) + " of a trigger in " + name + " is neither " +
                                          kFailedState + " nor " + kCompletedState);
        tr.next_state = *next;
      }
      b.triggers.push_back(std::move(tr));
    }
    return b;
  }

  OperatorHandlers operator_handlers(const std::string& name, const yaml::Node& key, const yaml::Node& n) {
    OperatorHandlers op;
    op.name = name;
    op.where = at(key);
    std::string label = "operator " + quoted(name);
    if (!n.is_map()) {
      report(at(key), label + " maps to its handlers (parameters, on_entry, completion_event, ...)");
      return op;
    }
    keys(n, {"parameters", "note", "stages", "name", "on_entry", "on_do", "on_exit", "completion_event",
             "completion_condition", "on_completion", "failure_events", "failure_conditions", "on_failure", "timeout"},
         label);
    // Parameters: "?w1 ?w2" as in PDDL, or a list.
    for (const auto& item : items(n["parameters"], label + " parameters")) {
      std::string s = item.scalar();
      std::size_t i = 0;
      while (i < s.size()) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        std::size_t j = i;
        while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
        if (j == i) break;
        std::string p = s.substr(i, j - i);
        std::transform(p.begin(), p.end(), p.begin(), [](unsigned char c) { return std::tolower(c); });
        if (p.size() < 2 || p[0] != '?' || !scenario::is_word(p.substr(1)))
          report(at(item), "parameter " + quoted(p) + " of " + label + " should be written ?name");
        else if (std::find(op.parameters.begin(), op.parameters.end(), p) != op.parameters.end())
          report(at(item), "parameter " + p + " of " + label + " is declared twice");
        else
          op.parameters.push_back(p);
        i = j;
      }
    }
    op.note = text(n["note"], label + " note").value_or("");
    const yaml::Node& stages = n["stages"];
    if (!stages) {
      if (n["name"]) report(at(n["name"]), "'name' names a stage of " + label + "; the operator has no 'stages'");
      op.stages.push_back(stage(n, label, op.where, op.parameters, false));
      return op;
    }
    // Several stages: the stage keys belong in them, not beside them.
    for (auto it = n.entries().begin(); it != n.entries().end(); ++it) {
      std::string k = it->first.is_scalar() ? it->first.scalar() : "";
      if (!k.empty() && k != "parameters" && k != "note" && k != "stages")
        report(at(it->first), quoted(k) + " of " + label + " belongs in one of its stages (it has 'stages')");
    }
    if (!stages.is_sequence() || stages.size() == 0) {
      report(at(stages), "'stages' of " + label + " is a list of stages, each {on_entry, completion_event, ...}");
      return op;
    }
    for (std::size_t i = 0; i < stages.size(); ++i) {
      const yaml::Node& sn = stages[i];
      std::string stage_label = "stage " + std::to_string(i + 1) + " of " + label;
      if (!sn.is_map()) {
        report(at(sn), stage_label + " is a mapping {name, note, on_entry, completion_event, ...}");
        continue;
      }
      keys(sn, {"name", "note", "on_entry", "on_do", "on_exit", "completion_event", "completion_condition",
                "on_completion", "failure_events", "failure_conditions", "on_failure", "timeout"},
           stage_label);
      Stage st = stage(sn, stage_label, at(sn), op.parameters, true);
      if (auto nm = text(sn["name"], stage_label + " name")) {
        if (!scenario::is_word(*nm))  // no brackets: they end the state's name
          report(at(sn["name"]), "name " + quoted(*nm) + " of " + stage_label + " is not a word");
        for (const Stage& other : op.stages)
          if (other.name == *nm)
            report(at(sn["name"]), "two stages of " + label + " are named " + quoted(*nm));
        st.name = *nm;
      }
      op.stages.push_back(std::move(st));
    }
    return op;
  }

  // A stage's keys, from the operator itself (one stage) or from one entry of its `stages`.
  // `entry`: one of `stages` (its note is its own).
  Stage stage(const yaml::Node& n, const std::string& label, const SourceLocation& where,
              const std::vector<std::string>& params, bool entry) {
    Stage st;
    st.where = where;
    if (entry) st.note = text(n["note"], label + " note").value_or("");  // else the operator's note
    st.on_entry = calls(n["on_entry"], label + " on_entry", &params);
    st.on_do = calls(n["on_do"], label + " on_do", &params);
    st.on_exit = calls(n["on_exit"], label + " on_exit", &params);
    if (auto e = text(n["completion_event"], label + " completion_event")) {
      st.completion_event = *e;
      if (!is_event_name(*e)) report(at(n["completion_event"]), "event name " + quoted(*e) + " is not a name");
    }
    if (n["completion_condition"]) {
      if (!n["completion_condition"].is_scalar()) report(at(n["completion_condition"]), "completion_condition is one handler call");
      else st.completion_condition = call(n["completion_condition"], &params);
    }
    if (st.completion_event.empty() && !n["completion_condition"])
      report(where, label + " needs a completion_event or a completion_condition: nothing would end the action");
    st.on_completion = calls(n["on_completion"], label + " on_completion", &params);
    for (const auto& e : items(n["failure_events"], label + " failure_events")) {
      if (!is_event_name(e.scalar())) report(at(e), "event name " + quoted(e.scalar()) + " is not a name");
      st.failure_events.push_back(e.scalar());
    }
    st.failure_conditions = calls(n["failure_conditions"], label + " failure_conditions", &params);
    st.on_failure = calls(n["on_failure"], label + " on_failure", &params);
    if (auto t = text(n["timeout"], label + " timeout")) {
      auto v = scenario::parse_integer(*t);
      if (!v || *v <= 0) report(at(n["timeout"]), "timeout " + quoted(*t) + " of " + label + " is not a positive whole number of seconds");
      else st.timeout_seconds = *v;
    }
    return st;
  }

  std::string file_;
  YamlReader yaml_;
};

}  // namespace

const OperatorHandlers* HandlerLibrary::find(std::string_view op) const {
  for (const auto& o : operators)
    if (o.name == op) return &o;
  return nullptr;
}

HandlerLibrary read_handler_library(std::string_view text, const std::string& filename) {
  return LibraryReader(text, filename).read();
}

}  // namespace midas::translate
