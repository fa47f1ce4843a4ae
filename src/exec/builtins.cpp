#include "exec/builtins.hpp"

#include <chrono>
#include <cstdio>
#include <cstdint>

namespace midas::exec {
namespace {

using I = std::int64_t;
constexpr std::size_t kMaxString = std::size_t{1} << 20;

void arithmetic(HandlerRegistry& r, std::string name, std::string summary, I (*op)(I, I)) {
  r.add(std::move(name), {"A", "B"}, op, std::move(summary));
}

void comparison(HandlerRegistry& r, std::string name, std::string summary, bool (*op)(I, I)) {
  r.add(std::move(name), {"A", "B"}, op, std::move(summary));
}

template <class Op>
I checked(Op op, I a, I b) {
  I result = 0;
  if (op(a, b, &result)) throw HandlerError("integer overflow");
  return result;
}

std::string agent_status(CallContext& ctx, bool brief) {
  std::string text = "agent " + std::string(ctx.agent()) + " in state " + std::string(ctx.state());
  if (!brief) {
    using std::chrono::duration;
    char buf[96];
    std::snprintf(buf, sizeof buf, " (tick %llu, %.3f s, %.3f s in the state)",
                  static_cast<unsigned long long>(ctx.tick()), duration<double>(ctx.now()).count(),
                  duration<double>(ctx.time_in_state()).count());
    text += buf;
  }
  return text;
}

std::string message_type(const Value& type) {
  if (const auto* s = std::get_if<std::string>(&type)) return *s;
  if (const auto* i = std::get_if<std::int64_t>(&type)) {
    switch (*i) {
      case 0: return "LOW";
      case 1: return "NORMAL";
      case 2: return "HIGH";
    }
  }
  return value_text(type);
}

}  // namespace

void add_builtins(HandlerRegistry& r) {
  // Messages and log.
  // The spelling of the seed's Table 3: displayMessage(Message="...", TYPE=$HIGH).
  // The message's importance is whatever the scenario passes: a word, a string, or one of the
  // integer constants of the handler libraries ($LOW 0, $NORMAL 1, $HIGH 2).
  auto display = [](CallContext& ctx) { ctx.display(ctx.string(0), message_type(ctx.arg(1))); };
  r.add(HandlerSpec{"DisplayMessage",
                    {Param{"Message", TypeSpec::of(ValueType::String), std::nullopt, {}},
                     Param{"Type", TypeSpec::any(), Value(std::string("INFO")), {}}},
                    std::nullopt,
                    "shows a message to the person (Type: $LOW, $NORMAL, $HIGH, or any word)",
                    display});
  // The spelling of the seed's Table 3: displayMessage(Message="...", TYPE=$HIGH).
  r.add(HandlerSpec{"displayMessage",
                    {Param{"Message", TypeSpec::of(ValueType::String), std::nullopt, {}},
                     Param{"TYPE", TypeSpec::any(), Value(std::string("INFO")), {}}},
                    std::nullopt,
                    "DisplayMessage as spelled in the seed's scenarios",
                    display});
  r.add("DisplayAgentStatus", {{"Brief", Value(false)}},
        [](CallContext& ctx, bool brief) { ctx.display(agent_status(ctx, brief), "STATUS"); },
        "shows the agent's current state (and tick and times unless Brief)");
  r.add("Log", {"Message", {"Level", Value(std::string("info"))}},
        [](CallContext& ctx, const std::string& message, const std::string& level) { ctx.log(message, level); },
        "writes a line to the log and the trace (level: info, warning, error, ...)");

  // Assignment: x = Set(value=...) stores any value into a variable of its type.
  r.add(HandlerSpec{"Set",
                    {Param{"Value", TypeSpec::any(), std::nullopt, {}}},
                    TypeSpec::same_as(0),
                    "returns its argument, to store it into a variable",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0)); }});

  // Integer arithmetic; overflow and division by zero fail the agent instead of wrapping.
  arithmetic(r, "Add", "A + B", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_add_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Subtract", "A - B", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_sub_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Multiply", "A * B", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_mul_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Divide", "A / B, rounded towards zero", [](I a, I b) {
    if (b == 0) throw HandlerError("division by zero");
    if (a == INT64_MIN && b == -1) throw HandlerError("integer overflow");
    return a / b;
  });
  arithmetic(r, "Modulo", "remainder of A / B, with the sign of A", [](I a, I b) {
    if (b == 0) throw HandlerError("division by zero");
    return b == -1 ? I{0} : a % b;
  });
  r.add("Concat", {"A", "B"},
        [](const std::string& a, const std::string& b) {
          // A scenario that doubles a string at every tick would otherwise exhaust the memory.
          if (a.size() + b.size() > kMaxString) throw HandlerError("string longer than 1 MiB");
          return a + b;
        },
        "the string A then B (at most 1 MiB)");

  // Comparisons and logic, for conditions.
  comparison(r, "Less", "A < B", [](I a, I b) { return a < b; });
  comparison(r, "LessEqual", "A <= B", [](I a, I b) { return a <= b; });
  comparison(r, "Greater", "A > B", [](I a, I b) { return a > b; });
  comparison(r, "GreaterEqual", "A >= B", [](I a, I b) { return a >= b; });
  r.add(HandlerSpec{"Equal",
                    {Param{"A", TypeSpec::any(), std::nullopt, {}}, Param{"B", TypeSpec::same_as(0), std::nullopt, {}}},
                    TypeSpec::of(ValueType::Boolean),
                    "A == B, for two values of the same type",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0) == ctx.arg(1)); }});
  r.add(HandlerSpec{"NotEqual",
                    {Param{"A", TypeSpec::any(), std::nullopt, {}}, Param{"B", TypeSpec::same_as(0), std::nullopt, {}}},
                    TypeSpec::of(ValueType::Boolean),
                    "A != B, for two values of the same type",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0) != ctx.arg(1)); }});
  r.add("Not", {"Value"}, [](bool v) { return !v; }, "logical not");
  r.add("And", {"A", "B"}, [](bool a, bool b) { return a && b; }, "logical and");
  r.add("Or", {"A", "B"}, [](bool a, bool b) { return a || b; }, "logical or");
  r.add("True", {}, [] { return true; }, "always holds: an unconditional transition");

  // Timers and events.
  r.add("WaitFor", {"Milliseconds"},
        [](CallContext& ctx, I ms) {
          return std::chrono::duration_cast<std::chrono::milliseconds>(ctx.time_in_state()).count() >= ms;
        },
        "holds once the agent has been Milliseconds ms in its current state");
  r.add("ElapsedInState", {"Seconds"},
        [](CallContext& ctx, I seconds) {
          return std::chrono::duration_cast<std::chrono::seconds>(ctx.time_in_state()).count() >= seconds;
        },
        "holds once the agent has been Seconds seconds in its current state");
  r.add("RaiseEvent", {"Event"}, [](CallContext& ctx, std::string_view event) { ctx.raise(event); },
        "raises an internal event, delivered to every agent at the next tick");
}

HandlerRegistry HandlerRegistry::with_builtins() {
  HandlerRegistry r;
  add_builtins(r);
  return r;
}

}  // namespace midas::exec
