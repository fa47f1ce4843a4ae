#pragma once
// Loading a scenario for execution: every handler call is checked against the registry and the
// scenario is compiled into flat tables where handlers, states, variables and events are indices,
// so that a tick does no name lookup and no allocation.
//
//   auto compiled = midas::exec::compile(scenario, handlers);  // throws InputError listing every problem
//   midas::exec::Executor executor(compiled);                  // see executor.hpp
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/diagnostic.hpp"
#include "exec/registry.hpp"
#include "scenario/scenario.hpp"

namespace midas::exec {

// A half-open range [first, first + count) into one of the tables below.
struct Span {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Lets maps keyed by std::string be searched with a std::string_view, without a copy.
struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

struct CompiledCall {
  std::uint32_t handler = 0;   // index into CompiledScenario::handlers
  Span args;                   // into CompiledScenario::args, in the order of the declared parameters
  std::uint32_t result_var = kNone;  // variable receiving the result; kNone when discarded
  bool has_result = false;           // the handler declares a result
  ValueType result_type = ValueType::Integer;  // its type for this call (SameAs resolved)
  Category category = Category::OnEntry;
};

// Where an argument's value comes from: a literal (or default) of the scenario, or a variable.
struct ArgSource {
  bool variable = false;
  std::uint32_t index = 0;  // into CompiledScenario::literals or the executor's variables
};

struct CompiledTrigger {
  bool on_event = true;
  std::uint32_t event = kNone;      // on_event: index into CompiledScenario::events
  std::uint32_t condition = kNone;  // !on_event: index into CompiledScenario::calls
  Span actions;                     // into calls
  std::uint32_t next_state = kNone; // index into states; kNone: stay
};

struct CompiledState {
  std::string name;
  scenario::StateKind kind = scenario::StateKind::Normal;
  bool all_states = false;
  Span on_entry, on_do, on_exit;  // into calls
  Span triggers;                  // into triggers
};

struct CompiledSequence {
  std::string name;
  Span states;                         // its states (AllStates excluded) in the states table
  std::uint32_t all_states = kNone;    // index of its AllStates in the states table
  std::uint32_t initial = kNone;
};

struct CompiledAgent {
  std::string name;
  std::uint32_t sequence = 0;
  int priority = 1;
};

struct CompiledVariable {
  std::string name;
  ValueType type = ValueType::Integer;
  bool constant = true;
  Value initial;
};

struct CompiledScenario {
  std::string name;
  std::vector<HandlerSpec> handlers;  // the handlers the scenario calls (copied from the registry)
  std::vector<CompiledCall> calls;
  std::vector<ArgSource> args;
  std::vector<Value> literals;
  std::vector<CompiledTrigger> triggers;
  std::vector<CompiledState> states;
  std::vector<CompiledSequence> sequences;
  std::vector<CompiledAgent> agents;  // in stepping order: by priority, then as declared
  std::vector<CompiledVariable> variables;
  std::vector<std::string> events;    // every event name a trigger waits for
  std::unordered_map<std::string, std::uint32_t, StringHash, std::equal_to<>> event_ids;

  std::uint32_t find_event(std::string_view name) const;  // kNone when no trigger waits for it
  std::uint32_t find_variable(std::string_view name) const;
};

// Every problem that would stop the scenario from running with these handlers, in scenario order:
// unknown handler, missing, unknown or repeated argument, wrong argument type, unknown variable,
// result stored into a constant or a variable of another type, condition that is not BOOLEAN,
// transition to an unknown state, sequence without exactly one initial state, agent without a
// sequence, ... Each names the state, the handler and the argument concerned.
std::vector<Diagnostic> check(const scenario::Scenario& scenario, const HandlerRegistry& handlers);

// The scenario ready to run; throws InputError with every diagnostic of check() when there is any.
CompiledScenario compile(const scenario::Scenario& scenario, const HandlerRegistry& handlers);

}  // namespace midas::exec
