#pragma once
// What a handler is to the executor: a C++ function with a declared signature (parameter names
// and types, result type), called with its arguments already evaluated and type-checked.
//
// Most handlers are registered from a plain lambda (see registry.hpp), which deduces the types.
// This header is the lower level: the signature as data, and the CallContext through which a
// handler reads its arguments, returns its result and reaches the executor (time, events, log).
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "exec/values.hpp"

namespace midas::exec {

using Duration = std::chrono::nanoseconds;

// Where a call sits in its state; the trace and the diagnostics name it.
enum class Category { OnEntry, OnDo, OnExit, Condition, Action };
std::string_view category_name(Category c);  // "ON_ENTRY", ..., "condition", "action"

// Thrown by a handler that cannot do its job at run time (division by zero, a component that
// refused a command). It ends the handler's agent as failed; the trace names state and handler.
class HandlerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The type of a parameter or of a result: one of the four scenario types, any type, or the
// type of another parameter of the same call (so that Set(Value=...) returns what it was given).
struct TypeSpec {
  enum class Kind { Exact, Any, SameAs };
  Kind kind = Kind::Exact;
  ValueType type = ValueType::Integer;  // Kind::Exact
  std::size_t param = 0;                // Kind::SameAs: index of the parameter

  static TypeSpec of(ValueType t) { return {Kind::Exact, t, 0}; }
  static TypeSpec any() { return {Kind::Any, ValueType::Integer, 0}; }
  static TypeSpec same_as(std::size_t param) { return {Kind::SameAs, ValueType::Integer, param}; }
};

struct Param {
  std::string name;
  TypeSpec type;
  std::optional<Value> default_value;  // absent: the argument is required
  // For STRING parameters: when not empty, a bare word argument (GripperAction=SOPEN_GRIPPER_FULL)
  // must be one of these, checked at load time.
  std::vector<std::string> words;
};

class CallContext;
using HandlerFn = std::function<void(CallContext&)>;

struct HandlerSpec {
  std::string name;
  std::vector<Param> params;
  std::optional<TypeSpec> result;  // absent: the handler returns nothing (a call may not store it)
  std::string summary;             // one line, shown by `midas exec --handlers`
  HandlerFn fn;
};

// Signature as a user reads it: "Add(a: INTEGER, b: INTEGER) -> INTEGER".
std::string signature_text(const HandlerSpec& h);

class Executor;

// A handler's view of its call. Arguments come in the order of the declared parameters, with
// defaults filled in, already of the declared types (checked at load time).
class CallContext {
 public:
  std::size_t arg_count() const { return arg_count_; }
  const Value& arg(std::size_t i) const { return *args_[i]; }
  const Value& arg(std::string_view name) const;  // by declared name; HandlerError if undeclared

  std::int64_t integer(std::size_t i) const { return get<std::int64_t>(i); }
  bool boolean(std::size_t i) const { return get<bool>(i); }
  const std::string& string(std::size_t i) const { return get<std::string>(i); }
  const Vector& vector(std::size_t i) const { return get<Vector>(i); }

  // The result; it must have the declared result type, and a handler that declares a result must
  // set it. The executor stores it into the call's variable, or tests it for a condition.
  void set_result(Value v) {
    *result_ = std::move(v);
    has_result_ = true;
  }
  void set_result(std::int64_t v) {
    *result_ = v;
    has_result_ = true;
  }
  void set_result(bool v) {
    *result_ = v;
    has_result_ = true;
  }

  // Time of the current tick since the run started (simulated or real), the tick number, and how
  // long the agent has been in its current state.
  Duration now() const;
  std::uint64_t tick() const;
  Duration time_in_state() const;

  std::string_view agent() const;
  std::string_view state() const;  // the current state of the agent (not "AllStates")
  std::string_view handler() const;
  Category category() const { return category_; }

  // An internal event, delivered to every agent at the next tick.
  void raise(std::string_view event);
  // A line for the user (DisplayMessage) or for the log (Log); both go to the trace too.
  void display(std::string_view message, std::string_view type = "INFO");
  void log(std::string_view message, std::string_view level = "info");
  // Ends the run after the current tick, as a stop request from outside would.
  void request_stop();

 private:
  friend class Executor;
  template <class T>
  const T& get(std::size_t i) const {
    if (const T* p = std::get_if<T>(args_[i])) return *p;
    bad_argument(i);
  }
  [[noreturn]] void bad_argument(std::size_t i) const;

  Executor* executor_ = nullptr;
  const Value* const* args_ = nullptr;
  std::size_t arg_count_ = 0;
  Value* result_ = nullptr;
  bool has_result_ = false;
  Category category_ = Category::OnEntry;
  std::uint32_t call_ = 0;   // index of the compiled call
  std::uint32_t agent_ = 0;  // index of the running agent
};

}  // namespace midas::exec
