#pragma once
// Scenarios written in C++ for the executor's tests, and a handler that records what ran.
#include <cstdint>
#include <string>
#include <vector>

#include "exec/executor.hpp"
#include "exec/registry.hpp"
#include "scenario/scenario.hpp"

namespace exec_test {

using midas::scenario::Argument;
using midas::scenario::HandlerCall;
using midas::scenario::Scenario;
using midas::scenario::StateKind;
using midas::scenario::Value;

inline Argument lit(std::string name, Value v) {
  Argument a;
  a.name = std::move(name);
  a.kind = Argument::Kind::Literal;
  a.literal = std::move(v);
  return a;
}
inline Argument lit(std::string name, const char* s) { return lit(std::move(name), Value(std::string(s))); }
inline Argument lit(std::string name, int i) { return lit(std::move(name), Value(std::int64_t{i})); }
inline Argument lit(std::string name, bool b) { return lit(std::move(name), Value(b)); }
inline Argument var(std::string name, std::string variable) {
  Argument a;
  a.name = std::move(name);
  a.kind = Argument::Kind::Variable;
  a.text = std::move(variable);
  return a;
}
inline Argument word(std::string name, std::string w) {
  Argument a;
  a.name = std::move(name);
  a.kind = Argument::Kind::Word;
  a.text = std::move(w);
  return a;
}

inline HandlerCall call(std::string handler, std::vector<Argument> args = {}, std::string result = {}, int line = 0) {
  HandlerCall c;
  c.handler = std::move(handler);
  c.args = std::move(args);
  c.result = std::move(result);
  c.where = {line ? "test.xml" : "", line, line ? 5 : 0};
  return c;
}
// Rec(tag="...") appends the tag to the recorder's log.
inline HandlerCall rec(std::string tag) { return call("Rec", {lit("tag", tag.c_str())}); }

class Builder;

class StateRef {
 public:
  StateRef(Scenario& s, std::size_t seq, std::size_t state, bool all) : s_(s), seq_(seq), state_(state), all_(all) {}
  StateRef& entry(HandlerCall c) { get().on_entry.push_back(std::move(c)); return *this; }
  StateRef& does(HandlerCall c) { get().on_do.push_back(std::move(c)); return *this; }
  StateRef& exit(HandlerCall c) { get().on_exit.push_back(std::move(c)); return *this; }
  StateRef& on_event(std::string event, std::string next, std::vector<HandlerCall> actions = {}) {
    midas::scenario::Trigger t;
    t.kind = midas::scenario::Trigger::Kind::Event;
    t.event = std::move(event);
    t.next_state = std::move(next);
    t.actions = std::move(actions);
    get().triggers.push_back(std::move(t));
    return *this;
  }
  StateRef& on_condition(HandlerCall c, std::string next, std::vector<HandlerCall> actions = {}) {
    midas::scenario::Trigger t;
    t.kind = midas::scenario::Trigger::Kind::Condition;
    t.condition = std::move(c);
    t.next_state = std::move(next);
    t.actions = std::move(actions);
    get().triggers.push_back(std::move(t));
    return *this;
  }
  midas::scenario::State& get() {
    auto& seq = s_.sequences[seq_];
    return all_ ? *seq.all_states : seq.states[state_];
  }

 private:
  Scenario& s_;
  std::size_t seq_, state_;
  bool all_;
};

class Builder {
 public:
  Builder() { s_.name = "test"; }
  Builder& variable(std::string name, Value initial, bool constant = false) {
    midas::scenario::Variable v;
    v.name = std::move(name);
    v.type = midas::scenario::type_of(initial);
    v.initial = std::move(initial);
    v.constant = constant;
    s_.variables.push_back(std::move(v));
    return *this;
  }
  Builder& sequence(std::string name) {
    midas::scenario::Sequence q;
    q.name = std::move(name);
    s_.sequences.push_back(std::move(q));
    return *this;
  }
  // A state of the last sequence declared.
  StateRef state(std::string name, StateKind kind = StateKind::Normal) {
    auto& seq = s_.sequences.back();
    midas::scenario::State st;
    st.name = std::move(name);
    st.kind = kind;
    st.where = {"test.xml", static_cast<int>(seq.states.size()) + 10, 3};
    seq.states.push_back(std::move(st));
    return StateRef(s_, s_.sequences.size() - 1, seq.states.size() - 1, false);
  }
  StateRef all_states() {
    auto& seq = s_.sequences.back();
    if (!seq.all_states) {
      seq.all_states.emplace();
      seq.all_states->name = midas::scenario::kAllStates;
    }
    return StateRef(s_, s_.sequences.size() - 1, 0, true);
  }
  StateRef edit(std::string name) {
    auto& seq = s_.sequences.back();
    for (std::size_t i = 0; i < seq.states.size(); ++i)
      if (seq.states[i].name == name) return StateRef(s_, s_.sequences.size() - 1, i, false);
    throw std::out_of_range(name);
  }
  Builder& agent(std::string name, std::string sequence, int priority = 1) {
    midas::scenario::Agent a;
    a.name = std::move(name);
    a.start_sequence = std::move(sequence);
    a.start_priority = priority;
    s_.agents.push_back(std::move(a));
    return *this;
  }
  Scenario& scenario() { return s_; }

 private:
  Scenario s_;
};

// Built-ins plus Rec(tag), which logs "tick:agent:tag" so that tests can assert the exact order.
struct Recorder {
  std::vector<std::string> log;
  midas::exec::HandlerRegistry registry = midas::exec::HandlerRegistry::with_builtins();
  bool with_ticks = false;
  Recorder() {
    registry.add("Rec", {"tag"}, [this](midas::exec::CallContext& ctx, const std::string& tag) {
      log.push_back(with_ticks ? std::to_string(ctx.tick()) + ":" + tag : tag);
    });
  }
};

}  // namespace exec_test
