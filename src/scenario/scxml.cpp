#include "scenario/scxml.hpp"

#include <set>
#include <unordered_map>

#include <pugixml.hpp>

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

void script(pugi::xml_node parent, const std::vector<HandlerCall>& calls) {
  if (calls.empty()) return;
  std::string text;
  for (const auto& c : calls) text += ecmascript_call(c) + ";";
  parent.append_child("script").text().set(text.c_str());
}

class ScxmlWriter {
 public:
  explicit ScxmlWriter(const Scenario& s) : s_(s) {}

  std::string write() {
    pugi::xml_document doc;
    pugi::xml_node decl = doc.append_child(pugi::node_declaration);
    decl.append_attribute("version").set_value("1.0");
    decl.append_attribute("encoding").set_value("UTF-8");
    pugi::xml_node root = doc.append_child("scxml");
    root.append_attribute("xmlns").set_value(kScxmlNamespace);
    root.append_attribute("xmlns:isen").set_value(kIsenScxmlNamespace);
    root.append_attribute("version").set_value("1.0");
    root.append_attribute("datamodel").set_value("ecmascript");
    if (!s_.name.empty()) root.append_attribute("name").set_value(s_.name.c_str());
    ids_.make("end");
    if (!s_.variables.empty()) {
      pugi::xml_node dm = root.append_child("datamodel");
      for (const auto& v : s_.variables) {
        pugi::xml_node d = dm.append_child("data");
        d.append_attribute("id").set_value(v.name.c_str());
        d.append_attribute("expr").set_value(js_value(v.initial).c_str());
        if (v.constant) d.append_attribute("isen:constant").set_value("true");
      }
    }
    bool single = s_.agents.size() == 1;
    pugi::xml_node agents = single ? root : root.append_child("parallel");
    if (!single) agents.append_attribute("id").set_value(ids_.make("agents").c_str());
    for (const auto& a : s_.agents) agent(agents, a, single);
    if (single) root.append_child("final").append_attribute("id").set_value("end");
    struct Out : pugi::xml_writer {
      std::string text;
      void write(const void* data, std::size_t size) override { text.append(static_cast<const char*>(data), size); }
    } out;
    doc.save(out, "  ", pugi::format_indent, pugi::encoding_utf8);
    return std::move(out.text);
  }

 private:
  void agent(pugi::xml_node parent, const Agent& a, bool ends_chart) {
    const Sequence* seq = s_.find_sequence(a.start_sequence);
    pugi::xml_node par = parent.append_child("parallel");
    std::string agent_id = ids_.make(a.name);
    par.append_attribute("id").set_value(agent_id.c_str());
    par.append_attribute("isen:agent").set_value(a.name.c_str());
    par.append_attribute("isen:start_priority").set_value(a.start_priority);
    if (!seq) return;
    // Ids first: transitions may lead forward.
    std::unordered_map<std::string, std::string> ids;
    std::string seq_id = ids_.make(agent_id + "." + seq->name);
    for (const auto& st : seq->states) ids.emplace(st.name, ids_.make(st.name));
    pugi::xml_node region = par.append_child("state");
    region.append_attribute("id").set_value(seq_id.c_str());
    region.append_attribute("isen:sequence").set_value(seq->name.c_str());
    if (const State* init = seq->initial()) region.append_attribute("initial").set_value(ids[init->name].c_str());
    for (const auto& st : seq->states) state(region, st, ids[st.name], ids);

    pugi::xml_node all = par.append_child("state");
    all.append_attribute("id").set_value(ids_.make(agent_id + "." + kAllStates).c_str());
    all.append_attribute("isen:name").set_value(kAllStates);
    if (seq->all_states) body(all, *seq->all_states, ids);
    if (ends_chart) {
      pugi::xml_node done = all.append_child("transition");
      done.append_attribute("event").set_value(("done.state." + seq_id).c_str());
      done.append_attribute("target").set_value("end");
    }
  }

  void state(pugi::xml_node parent, const State& st, const std::string& id,
             const std::unordered_map<std::string, std::string>& ids) {
    bool final = st.kind == StateKind::Final && st.triggers.empty() && st.on_do.empty();
    pugi::xml_node n = parent.append_child(final ? "final" : "state");
    n.append_attribute("id").set_value(id.c_str());
    n.append_attribute("isen:name").set_value(st.name.c_str());
    if (st.kind != StateKind::Normal && !final)
      n.append_attribute("isen:type").set_value(st.kind == StateKind::Initial ? "INITIAL_STATE" : "FINAL_STATE");
    if (!st.note.empty()) n.append_attribute("isen:note").set_value(st.note.c_str());
    body(n, st, ids);
  }

  void body(pugi::xml_node n, const State& st, const std::unordered_map<std::string, std::string>& ids) {
    if (!st.on_entry.empty()) script(n.append_child("onentry"), st.on_entry);
    if (!st.on_exit.empty()) script(n.append_child("onexit"), st.on_exit);
    if (!st.on_do.empty()) {
      pugi::xml_node t = n.append_child("transition");
      t.append_attribute("event").set_value("isen.tick");
      t.append_attribute("type").set_value("internal");
      script(t, st.on_do);
    }
    for (const auto& tr : st.triggers) {
      pugi::xml_node t = n.append_child("transition");
      if (tr.kind == Trigger::Kind::Event) t.append_attribute("event").set_value(tr.event.c_str());
      else t.append_attribute("cond").set_value(ecmascript_call(tr.condition).c_str());
      auto target = ids.find(tr.next_state);
      if (!tr.next_state.empty() && target != ids.end()) t.append_attribute("target").set_value(target->second.c_str());
      else t.append_attribute("type").set_value("internal");
      if (!tr.note.empty()) t.append_attribute("isen:note").set_value(tr.note.c_str());
      script(t, tr.actions);
    }
  }

  const Scenario& s_;
  Ids ids_;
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
