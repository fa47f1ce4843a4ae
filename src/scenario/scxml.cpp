#include "scenario/scxml.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include <pugixml.hpp>

#include "common/diagnostic.hpp"
#include "scenario/values.hpp"

namespace midas::scenario {
namespace {

std::string js_string(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    switch (c) {
      case '\'': out += "\\'"; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "'";
}

std::string js_value(const Value& v) {
  switch (type_of(v)) {
    case ValueType::Integer: return std::to_string(std::get<std::int64_t>(v));
    case ValueType::Boolean: return std::get<bool>(v) ? "true" : "false";
    case ValueType::String: return js_string(std::get<std::string>(v));
    case ValueType::Vector: {
      std::string out = "[";
      const auto& vec = std::get<Vector>(v);
      for (std::size_t i = 0; i < vec.size(); ++i) out += (i ? ", " : "") + number_text(vec[i]);
      return out + "]";
    }
  }
  return "null";
}

// Unique SCXML ids (NCName: a letter or '_' first, then letters, digits, '.', '-', '_').
class Ids {
 public:
  std::string make(std::string_view name) {
    std::string id;
    for (char c : name) {
      bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
      id += ok ? c : '_';
    }
    if (id.empty() || !((id[0] >= 'a' && id[0] <= 'z') || (id[0] >= 'A' && id[0] <= 'Z') || id[0] == '_')) id = "s_" + id;
    std::string unique = id;
    for (int n = 2; !taken_.insert(unique).second; ++n) unique = id + "_" + std::to_string(n);
    return unique;
  }

 private:
  std::set<std::string> taken_;
};

// SCXML's name attribute is an NMTOKEN: letters, digits, '.', '-', '_' and ':' only.
std::string nmtoken(std::string_view name) {
  std::string out;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
              c == '.' || c == ':';
    out += ok ? c : '_';
  }
  return out;
}

std::string calls_text(const std::vector<HandlerCall>& calls) {
  std::string text;
  for (const auto& c : calls) text += ecmascript_call(c) + "; ";
  return text;
}

void script(pugi::xml_node parent, const std::string& text) {
  if (!text.empty()) parent.append_child("script").text().set(text.c_str());
}

// The executor's bookkeeping, one ECMAScript object (`rt` is its data id, `running` the agents'
// ids in stepping order):
//   queue   the ISEN events received since the last tick; events: those of this tick;
//   turn    the agents still to step in this tick; phase: 'all' (AllStates' step is due) or
//           'state' (the current state's); used: the event AllStates' trigger took this step;
//   fired   the number of the trigger whose transition is to be taken; 0: none.
std::string runtime_expr(const std::vector<std::string>& running) {
  std::string list;
  for (const auto& id : running) list += (list.empty() ? "" : ", ") + js_string(id);
  return "({queue: [], events: [], running: [" + list +
         "], turn: [], phase: 'all', used: -1, fired: 0,\n"
         "  tick: function () { this.events = this.queue; this.queue = []; this.turn = this.running.slice(); "
         "this.phase = 'all'; this.used = -1; this.fired = 0; },\n"
         "  due: function (agent, phase) { return this.turn[0] === agent && this.phase === phase && this.fired === 0; },\n"
         "  take: function (name) { for (var i = 0; i < this.events.length; ++i) "
         "if (i !== this.used && this.events[i] === name) { this.used = i; return true; } return false; },\n"
         "  fire: function (trigger) { this.fired = trigger; },\n"
         "  next: function () { this.turn.shift(); this.phase = 'all'; this.used = -1; this.fired = 0; },\n"
         "  ended: function (agent) { this.running.splice(this.running.indexOf(agent), 1); this.next(); }})";
}

class ScxmlWriter {
 public:
  explicit ScxmlWriter(const Scenario& s) : s_(s) {}

  std::string write() {
    refuse_tick_events();
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version").set_value("1.0");
    decl.append_attribute("encoding").set_value("UTF-8");
    pugi::xml_node root = doc.append_child("scxml");
    root.append_attribute("xmlns").set_value(kScxmlNamespace);
    root.append_attribute("xmlns:isen").set_value(kIsenScxmlNamespace);
    root.append_attribute("version").set_value("1.0");
    root.append_attribute("datamodel").set_value("ecmascript");
    if (!s_.name.empty()) {
      std::string token = nmtoken(s_.name);
      root.append_attribute("name").set_value(token.c_str());
      if (token != s_.name) root.append_attribute("isen:name").set_value(s_.name.c_str());
    }
    // Data and state ids share one id space in SCXML: data take the variables' names as they are
    // (scripts refer to them), so they are reserved before any state is named.
    for (const char* fixed : {"scenario", "agents", "end"}) ids_.make(fixed);
    for (const auto& v : s_.variables) ids_.make(v.name);
    rt_ = runtime_name();
    root.append_attribute("initial").set_value("scenario");
    pugi::xml_node dm = root.append_child("datamodel");
    for (const auto& v : s_.variables) {
      pugi::xml_node d = dm.append_child("data");
      d.append_attribute("id").set_value(v.name.c_str());
      d.append_attribute("expr").set_value(js_value(v.initial).c_str());
      if (v.constant) d.append_attribute("isen:constant").set_value("true");
    }

    pugi::xml_node top = root.append_child("state");
    top.append_attribute("id").set_value("scenario");
    // ISEN events wait in the queue for the tick; the engine's internal and platform events
    // (done.state.*, error.*) are not ISEN events, whatever their names.
    pugi::xml_node queue = top.append_child("transition");
    queue.append_attribute("event").set_value("*");
    queue.append_attribute("cond").set_value(
        ("_event.type === 'external' && _event.name !== '" + std::string(kScxmlTickEvent) + "'").c_str());
    script(queue, rt_ + ".queue.push(_event.name);");
    pugi::xml_node tick = top.append_child("transition");
    tick.append_attribute("event").set_value(kScxmlTickEvent);
    tick.append_attribute("cond").set_value("_event.type === 'external'");
    script(tick, rt_ + ".tick();");
    pugi::xml_node done = top.append_child("transition");
    done.append_attribute("event").set_value("done.state.agents");
    done.append_attribute("cond").set_value("_event.type !== 'external'");
    done.append_attribute("target").set_value("end");

    pugi::xml_node agents = top.append_child("parallel");
    agents.append_attribute("id").set_value("agents");
    std::vector<std::string> running;
    for (const Agent* a : stepping_order()) agent(agents, *a, running);
    root.append_child("final").append_attribute("id").set_value("end");

    pugi::xml_node rt = dm.append_child("data");
    rt.append_attribute("id").set_value(rt_.c_str());
    rt.append_attribute("expr").set_value(runtime_expr(running).c_str());

    struct Out : pugi::xml_writer {
      std::string text;
      void write(const void* data, std::size_t size) override { text.append(static_cast<const char*>(data), size); }
    } out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return std::move(out.text);
  }

 private:
  void refuse_tick_events() const {
    std::vector<Diagnostic> problems;
    auto visit = [&](const State& st) {
      for (const auto& t : st.triggers)
        if (t.kind == Trigger::Kind::Event && t.event == kScxmlTickEvent)
          problems.push_back({t.where, "state '" + st.name + "' waits for the event '" + t.event +
                                           "', which the SCXML view reserves for the executor's tick; rename it"});
    };
    for (const auto& seq : s_.sequences) {
      if (seq.all_states) visit(*seq.all_states);
      for (const auto& st : seq.states) visit(st);
    }
    if (!problems.empty()) throw InputError(std::move(problems));
  }

  // "isen", or "isen_2"... when a variable or a handler of the scenario has that name.
  std::string runtime_name() {
    std::set<std::string> handlers;
    auto note = [&](const std::vector<HandlerCall>& calls) {
      for (const auto& c : calls) handlers.insert(c.handler);
    };
    auto visit = [&](const State& st) {
      for (const auto* list : {&st.on_entry, &st.on_do, &st.on_exit}) note(*list);
      for (const auto& t : st.triggers) {
        note(t.actions);
        handlers.insert(t.condition.handler);
      }
    };
    for (const auto& seq : s_.sequences) {
      if (seq.all_states) visit(*seq.all_states);
      for (const auto& st : seq.states) visit(st);
    }
    std::string name = ids_.make("isen");
    while (handlers.count(name)) name = ids_.make("isen");
    return name;
  }

  // By start priority, equal priorities in declared order: the executor's stepping order.
  std::vector<const Agent*> stepping_order() const {
    std::vector<const Agent*> order;
    for (const auto& a : s_.agents) order.push_back(&a);
    std::stable_sort(order.begin(), order.end(),
                     [](const Agent* x, const Agent* y) { return x->start_priority < y->start_priority; });
    return order;
  }

  void agent(pugi::xml_node parent, const Agent& a, std::vector<std::string>& running) {
    const Sequence* seq = s_.find_sequence(a.start_sequence);
    pugi::xml_node n = parent.append_child("state");
    std::string agent_id = ids_.make(a.name);
    n.append_attribute("id").set_value(agent_id.c_str());
    n.append_attribute("isen:agent").set_value(a.name.c_str());
    n.append_attribute("isen:start_priority").set_value(a.start_priority);
    std::string ended_id = ids_.make(agent_id + ".ended");
    const State* init = seq ? seq->initial() : nullptr;
    if (!init) {  // nothing to run (the reader refuses such a scenario)
      n.append_child("final").append_attribute("id").set_value(ended_id.c_str());
      return;
    }
    running.push_back(agent_id);
    // Ids first: transitions may lead forward.
    std::unordered_map<std::string, std::string> ids;
    std::string run_id = ids_.make(agent_id + ".run");
    finals_.clear();
    trigger_ids_.clear();
    for (const auto& st : seq->states) {
      ids.emplace(st.name, ids_.make(st.name));
      if (st.kind == StateKind::Final) finals_.insert(st.name);
    }
    n.append_attribute("initial").set_value(run_id.c_str());

    pugi::xml_node run = n.append_child("state");
    run.append_attribute("id").set_value(run_id.c_str());
    run.append_attribute("isen:sequence").set_value(seq->name.c_str());
    run.append_attribute("isen:name").set_value(kAllStates);
    run.append_attribute("initial").set_value(ids[init->name].c_str());
    const State none;
    const State& all = seq->all_states ? *seq->all_states : none;
    if (!all.on_entry.empty()) script(run.append_child("onentry"), calls_text(all.on_entry));
    if (!all.on_exit.empty()) script(run.append_child("onexit"), calls_text(all.on_exit));
    Agenda agenda{agent_id, run_id, true};
    step(run, all, agenda, ids);
    transitions(run, all, agenda, ids);
    for (const auto& st : seq->states) state(run, st, agent_id, ids);

    pugi::xml_node end = n.append_child("transition");
    end.append_attribute("event").set_value(("done.state." + run_id).c_str());
    end.append_attribute("cond").set_value("_event.type !== 'external'");
    end.append_attribute("target").set_value(ended_id.c_str());
    end.append_attribute("type").set_value("internal");
    script(end, rt_ + ".ended(" + js_string(agent_id) + ");");
    n.append_child("final").append_attribute("id").set_value(ended_id.c_str());
  }

  // Whose step a transition belongs to: the agent, the SCXML state holding the triggers, and
  // whether that is AllStates (the agent's run) or the current state.
  struct Agenda {
    std::string agent;
    std::string owner;
    bool all_states = false;
  };

  void state(pugi::xml_node parent, const State& st, const std::string& agent_id,
             const std::unordered_map<std::string, std::string>& ids) {
    const std::string& id = ids.at(st.name);
    // A FINAL_STATE ends the agent as soon as it is entered: its ON_DO and triggers never run.
    bool final = st.kind == StateKind::Final;
    pugi::xml_node n = parent.append_child(final ? "final" : "state");
    n.append_attribute("id").set_value(id.c_str());
    n.append_attribute("isen:name").set_value(st.name.c_str());
    if (st.kind == StateKind::Initial) n.append_attribute("isen:type").set_value("INITIAL_STATE");
    if (!st.note.empty()) n.append_attribute("isen:note").set_value(st.note.c_str());
    if (!st.on_entry.empty()) script(n.append_child("onentry"), calls_text(st.on_entry));
    if (!st.on_exit.empty()) script(n.append_child("onexit"), calls_text(st.on_exit));
    if (final) return;
    Agenda agenda{agent_id, id, false};
    step(n, st, agenda, ids);
    transitions(n, st, agenda, ids);
  }

  // Each trigger that leads somewhere has a number of its own in the chart (two agents running
  // one sequence have their own); 0 is none.
  std::string trigger_id(const Trigger& t) {
    auto it = trigger_ids_.find(&t);
    if (it == trigger_ids_.end()) it = trigger_ids_.emplace(&t, ++triggers_).first;
    return std::to_string(it->second);
  }

  static bool leads(const Trigger& t, const std::unordered_map<std::string, std::string>& ids) {
    return !t.next_state.empty() && ids.count(t.next_state);
  }

  // The step of AllStates or of the current state: its ON_DO, then its triggers in declared
  // order; the first that holds runs its actions here (before any ON_EXIT, as the executor does)
  // and, when it leads somewhere, names itself in `fired` for the transition below.
  void step(pugi::xml_node n, const State& st, const Agenda& agenda,
            const std::unordered_map<std::string, std::string>& ids) {
    pugi::xml_node t = n.append_child("transition");
    t.append_attribute("cond").set_value(
        (rt_ + ".due(" + js_string(agenda.agent) + ", '" + (agenda.all_states ? "all" : "state") + "')").c_str());
    t.append_attribute("isen:step").set_value(agenda.all_states ? "AllStates" : "state");
    std::string head = agenda.all_states ? rt_ + ".phase = 'state'; " : std::string();
    script(t, head + calls_text(st.on_do));
    const std::string next = rt_ + ".next();";
    if (st.triggers.empty()) {
      if (!agenda.all_states) script(t, next);
      return;
    }
    pugi::xml_node chain = t.append_child("if");
    pugi::xml_node branch = chain;
    for (std::size_t i = 0; i < st.triggers.size(); ++i) {
      const Trigger& tr = st.triggers[i];
      std::string cond = tr.kind == Trigger::Kind::Event ? rt_ + ".take(" + js_string(tr.event) + ")"
                                                         : ecmascript_call(tr.condition);
      if (i > 0) branch = chain.append_child("elseif");
      branch.append_attribute("cond").set_value(cond.c_str());
      std::string then = calls_text(tr.actions);
      if (leads(tr, ids)) then += rt_ + ".fire(" + trigger_id(tr) + ");";
      else if (!agenda.all_states) then += next;
      script(chain, then);
    }
    if (!agenda.all_states) {
      chain.append_child("else");
      script(chain, next);
    }
  }

  // One eventless transition per trigger that leads somewhere, taken once the step chose it.
  // From AllStates it is internal: the agent's run (AllStates' ON_ENTRY and ON_EXIT) stays.
  void transitions(pugi::xml_node n, const State& st, const Agenda& agenda,
                   const std::unordered_map<std::string, std::string>& ids) {
    for (std::size_t i = 0; i < st.triggers.size(); ++i) {
      const Trigger& tr = st.triggers[i];
      if (!leads(tr, ids)) continue;
      pugi::xml_node t = n.append_child("transition");
      t.append_attribute("cond").set_value((rt_ + ".fired === " + trigger_id(tr)).c_str());
      t.append_attribute("target").set_value(ids.at(tr.next_state).c_str());
      if (agenda.all_states) t.append_attribute("type").set_value("internal");
      if (!tr.note.empty()) t.append_attribute("isen:note").set_value(tr.note.c_str());
      // Into a final state the turn ends when the agent has ended (done.state.<run>).
      script(t, finals_.count(tr.next_state) ? rt_ + ".fired = 0;" : rt_ + ".next();");
    }
  }

  const Scenario& s_;
  Ids ids_;
  std::string rt_;
  std::unordered_set<std::string> finals_;  // the final states of the agent's sequence
  std::unordered_map<const Trigger*, std::size_t> trigger_ids_;  // of the agent being written
  std::size_t triggers_ = 0;
};

}  // namespace

std::string ecmascript_call(const HandlerCall& call) {
  std::string out;
  if (!call.result.empty()) out += call.result + " = ";
  out += call.handler + "({";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    const Argument& a = call.args[i];
    out += (i ? ", " : "") + a.name + ": ";
    switch (a.kind) {
      case Argument::Kind::Literal: out += js_value(a.literal); break;
      case Argument::Kind::Word: out += js_string(a.text); break;
      case Argument::Kind::Variable: out += a.text; break;
    }
  }
  return out + "})";
}

std::string write_scxml(const Scenario& scenario) { return ScxmlWriter(scenario).write(); }

}  // namespace midas::scenario
