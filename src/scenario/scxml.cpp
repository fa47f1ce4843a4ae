#include "scenario/scxml.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "common/diagnostic.hpp"
#include "scenario/values.hpp"
#include "scenario/xml_out.hpp"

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
         "], turn: [], phase: 'all', used: -1, fired: 0, "
         "tick: function () { this.events = this.queue; this.queue = []; this.turn = this.running.slice(); "
         "this.phase = 'all'; this.used = -1; this.fired = 0; }, "
         "due: function (agent, phase) { return this.turn[0] === agent && this.phase === phase && this.fired === 0; }, "
         "take: function (name) { for (var i = 0; i < this.events.length; ++i) "
         "if (i !== this.used && this.events[i] === name) { this.used = i; return true; } return false; }, "
         "fire: function (trigger) { this.fired = trigger; }, "
         "next: function () { this.turn.shift(); this.phase = 'all'; this.used = -1; this.fired = 0; }, "
         "ended: function (agent) { this.running.splice(this.running.indexOf(agent), 1); this.next(); }})";
}

class ScxmlWriter {
 public:
  explicit ScxmlWriter(const Scenario& s) : s_(s), x_(4096) {}

  std::string write() {
    refuse_tick_events();
    // Data and state ids share one id space in SCXML: data take the variables' names as they are
    // (scripts refer to them), so they are reserved before any state is named.
    for (const char* fixed : {"scenario", "agents", "end"}) ids_.make(fixed);
    for (const auto& v : s_.variables) ids_.make(v.name);
    rt_ = runtime_name();
    std::vector<AgentIds> agents;
    std::vector<std::string> running;
    for (const Agent* a : stepping_order()) {
      AgentIds ids{a, ids_.make(a->name), {}, {}};
      ids.run = ids_.make(ids.id + ".run");
      ids.ended = ids_.make(ids.id + ".ended");
      const Sequence* seq = s_.find_sequence(a->start_sequence);
      if (seq && seq->initial()) running.push_back(ids.id);
      agents.push_back(std::move(ids));
    }

    x_.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x_.open("scxml");
    x_.attr("xmlns", kScxmlNamespace);
    x_.attr("xmlns:isen", kIsenScxmlNamespace);
    x_.attr("version", "1.0");
    x_.attr("datamodel", "ecmascript");
    if (!s_.name.empty()) {
      std::string token = nmtoken(s_.name);
      x_.attr("name", token);
      if (token != s_.name) x_.attr("isen:name", s_.name);
    }
    x_.attr("initial", "scenario");
    x_.open("datamodel");
    for (const auto& v : s_.variables) {
      x_.open("data");
      x_.attr("id", v.name);
      x_.attr("expr", js_value(v.initial));
      if (v.constant) x_.attr("isen:constant", "true");
      x_.close();
    }
    x_.open("data");
    x_.attr("id", rt_);
    x_.attr("expr", runtime_expr(running));
    x_.close();
    x_.close();

    x_.open("state");
    x_.attr("id", "scenario");
    // ISEN events wait in the queue for the tick; the engine's internal and platform events
    // (done.state.*, error.*) are not ISEN events, whatever their names.
    x_.open("transition");
    x_.attr("event", "*");
    x_.attr("cond", "_event.type === 'external' && _event.name !== '" + std::string(kScxmlTickEvent) + "'");
    script(rt_ + ".queue.push(_event.name);");
    x_.close();
    x_.open("transition");
    x_.attr("event", kScxmlTickEvent);
    x_.attr("cond", "_event.type === 'external'");
    script(rt_ + ".tick();");
    x_.close();
    x_.open("transition");
    x_.attr("event", "done.state.agents");
    x_.attr("cond", "_event.type !== 'external'");
    x_.attr("target", "end");
    x_.close();
    x_.open("parallel");
    x_.attr("id", "agents");
    for (const AgentIds& a : agents) agent(a);
    x_.close();
    x_.close();
    x_.open("final");
    x_.attr("id", "end");
    x_.close();
    x_.close();
    return x_.take();
  }

 private:
  struct AgentIds {
    const Agent* agent;
    std::string id, run, ended;
  };

  void script(const std::string& text) {
    if (!text.empty()) x_.text_element("script", text);
  }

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

  void agent(const AgentIds& a) {
    const Sequence* seq = s_.find_sequence(a.agent->start_sequence);
    const State* init = seq ? seq->initial() : nullptr;
    x_.open("state");
    x_.attr("id", a.id);
    x_.attr("isen:agent", a.agent->name);
    x_.attr("isen:start_priority", std::to_string(a.agent->start_priority));
    if (!init) {  // nothing to run (the reader refuses such a scenario)
      x_.open("final");
      x_.attr("id", a.ended);
      x_.close();
      x_.close();
      return;
    }
    x_.attr("initial", a.run);
    // Ids first: transitions may lead forward.
    std::unordered_map<std::string, std::string> ids;
    finals_.clear();
    trigger_ids_.clear();
    for (const auto& st : seq->states) {
      ids.emplace(st.name, ids_.make(st.name));
      if (st.kind == StateKind::Final) finals_.insert(st.name);
    }

    x_.open("state");
    x_.attr("id", a.run);
    x_.attr("isen:sequence", seq->name);
    x_.attr("isen:name", kAllStates);
    x_.attr("initial", ids[init->name]);
    const State none;
    const State& all = seq->all_states ? *seq->all_states : none;
    calls("onentry", all.on_entry);
    calls("onexit", all.on_exit);
    Agenda agenda{a.id, true};
    step(all, agenda, ids);
    transitions(all, agenda, ids);
    for (const auto& st : seq->states) state(st, a.id, ids);
    x_.close();

    x_.open("transition");
    x_.attr("event", "done.state." + a.run);
    x_.attr("cond", "_event.type !== 'external'");
    x_.attr("target", a.ended);
    x_.attr("type", "internal");
    script(rt_ + ".ended(" + js_string(a.id) + ");");
    x_.close();
    x_.open("final");
    x_.attr("id", a.ended);
    x_.close();
    x_.close();
  }

  // <onentry> / <onexit> with one script of the calls, if any.
  void calls(const char* block, const std::vector<HandlerCall>& list) {
    if (list.empty()) return;
    x_.open(block);
    script(calls_text(list));
    x_.close();
  }

  // Whose step a transition belongs to: the agent, and whether it is AllStates' (the agent's
  // run) or the current state's.
  struct Agenda {
    std::string agent;
    bool all_states = false;
  };

  void state(const State& st, const std::string& agent_id, const std::unordered_map<std::string, std::string>& ids) {
    // A FINAL_STATE ends the agent as soon as it is entered: its ON_DO and triggers never run.
    bool final = st.kind == StateKind::Final;
    x_.open(final ? "final" : "state");
    x_.attr("id", ids.at(st.name));
    x_.attr("isen:name", st.name);
    if (st.kind == StateKind::Initial) x_.attr("isen:type", "INITIAL_STATE");
    if (!st.note.empty()) x_.attr("isen:note", st.note);
    calls("onentry", st.on_entry);
    calls("onexit", st.on_exit);
    if (!final) {
      Agenda agenda{agent_id, false};
      step(st, agenda, ids);
      transitions(st, agenda, ids);
    }
    x_.close();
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
  void step(const State& st, const Agenda& agenda, const std::unordered_map<std::string, std::string>& ids) {
    x_.open("transition");
    x_.attr("cond", rt_ + ".due(" + js_string(agenda.agent) + ", '" + (agenda.all_states ? "all" : "state") + "')");
    x_.attr("isen:step", agenda.all_states ? "AllStates" : "state");
    std::string head = agenda.all_states ? rt_ + ".phase = 'state'; " : std::string();
    script(head + calls_text(st.on_do));
    const std::string next = rt_ + ".next();";
    if (st.triggers.empty()) {
      if (!agenda.all_states) script(next);
      x_.close();
      return;
    }
    x_.open("if");
    for (std::size_t i = 0; i < st.triggers.size(); ++i) {
      const Trigger& tr = st.triggers[i];
      std::string cond = tr.kind == Trigger::Kind::Event ? rt_ + ".take(" + js_string(tr.event) + ")"
                                                         : ecmascript_call(tr.condition);
      if (i > 0) x_.open("elseif");
      x_.attr("cond", cond);
      if (i > 0) x_.close();
      std::string then = calls_text(tr.actions);
      if (leads(tr, ids)) then += rt_ + ".fire(" + trigger_id(tr) + ");";
      else if (!agenda.all_states) then += next;
      script(then);
    }
    if (!agenda.all_states) {
      x_.open("else");
      x_.close();
      script(next);
    }
    x_.close();
    x_.close();
  }

  // One eventless transition per trigger that leads somewhere, taken once the step chose it.
  // From AllStates it is internal: the agent's run (AllStates' ON_ENTRY and ON_EXIT) stays.
  void transitions(const State& st, const Agenda& agenda, const std::unordered_map<std::string, std::string>& ids) {
    for (const Trigger& tr : st.triggers) {
      if (!leads(tr, ids)) continue;
      x_.open("transition");
      x_.attr("cond", rt_ + ".fired === " + trigger_id(tr));
      x_.attr("target", ids.at(tr.next_state));
      if (agenda.all_states) x_.attr("type", "internal");
      if (!tr.note.empty()) x_.attr("isen:note", tr.note);
      // Into a final state the turn ends when the agent has ended (done.state.<run>).
      script(finals_.count(tr.next_state) ? rt_ + ".fired = 0;" : rt_ + ".next();");
      x_.close();
    }
  }

  const Scenario& s_;
  XmlOut x_;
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
