#pragma once
// The scenario of the seed (sections III.B, IV.B-C, Table 3) as plain data: what the translator
// writes, what the ISEN XML reader and writer exchange, and what the executor runs.
//
// This header is the contract between src/scenario (XML, DOT, SCXML), src/translate and
// src/exec. It holds no behaviour beyond small lookups.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::scenario {

enum class ValueType { Integer, Boolean, String, Vector };

// VECTOR holds numbers (the seed's "(11,22,33)"); doubles so that Cartesian poses fit.
using Vector = std::vector<double>;
using Value = std::variant<std::int64_t, bool, std::string, Vector>;

ValueType type_of(const Value& v);

// A constant or a variable of the scenario, with its initial contents.
struct Variable {
  std::string name;
  ValueType type = ValueType::Integer;
  Value initial;
  bool constant = true;  // <constant> in the XML; a handler may not store into a constant
  SourceLocation where;
  bool operator==(const Variable& o) const {  // locations aside
    return name == o.name && type == o.type && initial == o.initial && constant == o.constant;
  }
};

// One argument of a handler call: `arg=value`.
struct Argument {
  enum class Kind {
    Literal,   // an integer, boolean, "quoted string" or (1,2,3) vector, in `literal`
    Word,      // a bare word such as SOPEN_GRIPPER_FULL (an enumerated value), in `text`
    Variable,  // $name: a variable or constant of the scenario, name in `text` (without '$')
  };
  std::string name;
  Kind kind = Kind::Literal;
  Value literal;
  std::string text;
  bool operator==(const Argument&) const = default;
};

// `Name(arg=value, ...)`, optionally storing its result: the textual syntax is defined and
// documented by the handler-call parser in this library.
struct HandlerCall {
  std::string handler;
  std::vector<Argument> args;
  std::string result;  // variable receiving the handler's result; empty when discarded
  SourceLocation where;
  bool operator==(const HandlerCall& o) const {
    return handler == o.handler && args == o.args && result == o.result;
  }
};

// What makes a state leave: an event from the queue, or a condition (a handler returning BOOLEAN).
// Triggers of a state are checked in declared order; events and conditions interleave.
struct Trigger {
  enum class Kind { Event, Condition };
  Kind kind = Kind::Event;
  std::string event;        // Kind::Event: the event's name
  HandlerCall condition;    // Kind::Condition: the test
  std::vector<HandlerCall> actions;  // run when the trigger fires, before the transition
  std::string next_state;   // empty: stay in the state (the actions still run)
  std::string note;
  SourceLocation where;             // the on_event / on_condition element
  SourceLocation next_state_where;  // the transition's next_state, for "no such state" errors
  bool operator==(const Trigger& o) const {  // locations aside
    return kind == o.kind && event == o.event && condition == o.condition && actions == o.actions &&
           next_state == o.next_state && note == o.note;
  }
};

enum class StateKind { Initial, Normal, Final };

struct State {
  std::string name;
  StateKind kind = StateKind::Normal;
  std::string note;
  std::vector<HandlerCall> on_entry, on_do, on_exit;
  std::vector<Trigger> triggers;
  SourceLocation where;
  bool operator==(const State& o) const {  // locations aside
    return name == o.name && kind == o.kind && note == o.note && on_entry == o.on_entry && on_do == o.on_do &&
           on_exit == o.on_exit && triggers == o.triggers;
  }
};

// A sequence of states. The state named "AllStates" is held apart: it is always active while the
// agent runs this sequence, and its triggers may lead to any state of the sequence.
struct Sequence {
  std::string name;
  std::vector<State> states;
  std::optional<State> all_states;
  SourceLocation where;

  const State* find(const std::string& state) const;
  const State* initial() const;
  bool operator==(const Sequence& o) const {  // locations aside
    return name == o.name && states == o.states && all_states == o.all_states;
  }
};

struct Agent {
  std::string name;
  std::string start_sequence;
  int start_priority = 1;  // lower runs first within a tick
  SourceLocation where;
  bool operator==(const Agent& o) const {  // locations aside
    return name == o.name && start_sequence == o.start_sequence && start_priority == o.start_priority;
  }
};

struct Scenario {
  std::string name;
  std::vector<Variable> variables;  // constants and variables, in declared order
  std::vector<Sequence> sequences;
  std::vector<Agent> agents;

  const Sequence* find_sequence(const std::string& name) const;
  const Variable* find_variable(const std::string& name) const;
  bool operator==(const Scenario&) const = default;  // locations aside (members compare so)
};

inline constexpr const char* kAllStates = "AllStates";

}  // namespace midas::scenario
