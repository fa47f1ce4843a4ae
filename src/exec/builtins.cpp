#include "exec/builtins.hpp"

#include <chrono>
#include <cstdint>

namespace midas::exec {
namespace {

using I = std::int64_t;

void arithmetic(HandlerRegistry& r, std::string name, std::string summary, I (*op)(I, I)) {
  r.add(std::move(name), {"a", "b"}, op, std::move(summary));
}

void comparison(HandlerRegistry& r, std::string name, std::string summary, bool (*op)(I, I)) {
  r.add(std::move(name), {"a", "b"}, op, std::move(summary));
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
    text += " (tick " + std::to_string(ctx.tick()) + ", " +
            std::to_string(duration<double>(ctx.now()).count()) + " s, " +
            std::to_string(duration<double>(ctx.time_in_state()).count()) + " s in the state)";
  }
  return text;
}

}  // namespace

void add_builtins(HandlerRegistry& r) {
  // Messages and log.
  r.add("DisplayMessage", {"message", {"type", Value(std::string("INFO"))}},
        [](CallContext& ctx, const std::string& message, const std::string& type) { ctx.display(message, type); },
        "shows a message to the user (type: INFO, HIGH, ...)");
  // The spelling of the seed's Table 3: displayMessage(Message="...", TYPE=$HIGH).
  // Its TYPE is $HIGH there, a constant whose type the paper does not show: any type is taken.
  r.add(HandlerSpec{"displayMessage",
                    {Param{"Message", TypeSpec::of(ValueType::String), std::nullopt, {}},
                     Param{"TYPE", TypeSpec::any(), Value(std::string("INFO")), {}}},
                    std::nullopt,
                    "DisplayMessage as spelled in the seed's scenarios",
                    [](CallContext& ctx) {
                      const Value& type = ctx.arg(1);
                      ctx.display(ctx.string(0), std::holds_alternative<std::string>(type)
                                                     ? std::get<std::string>(type)
                                                     : value_text(type));
                    }});
  r.add("DisplayAgentStatus", {{"Brief", Value(false)}},
        [](CallContext& ctx, bool brief) { ctx.display(agent_status(ctx, brief), "STATUS"); },
        "shows the agent's current state (and tick and times unless Brief)");
  r.add("Log", {"message", {"level", Value(std::string("info"))}},
        [](CallContext& ctx, const std::string& message, const std::string& level) { ctx.log(message, level); },
        "writes a line to the log and the trace (level: info, warning, error, ...)");

  // Assignment: x = Set(value=...) stores any value into a variable of its type.
  r.add(HandlerSpec{"Set",
                    {Param{"value", TypeSpec::any(), std::nullopt, {}}},
                    TypeSpec::same_as(0),
                    "returns its argument, to store it into a variable",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0)); }});

  // Integer arithmetic; overflow and division by zero fail the agent instead of wrapping.
  arithmetic(r, "Add", "a + b", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_add_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Subtract", "a - b", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_sub_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Multiply", "a * b", [](I a, I b) { return checked([](I x, I y, I* r) { return __builtin_mul_overflow(x, y, r); }, a, b); });
  arithmetic(r, "Divide", "a / b, rounded towards zero", [](I a, I b) {
    if (b == 0) throw HandlerError("division by zero");
    if (a == INT64_MIN && b == -1) throw HandlerError("integer overflow");
    return a / b;
  });
  arithmetic(r, "Modulo", "remainder of a / b, with the sign of a", [](I a, I b) {
    if (b == 0) throw HandlerError("division by zero");
    return b == -1 ? I{0} : a % b;
  });
  r.add("Concat", {"a", "b"}, [](const std::string& a, const std::string& b) { return a + b; }, "the string a then b");

  // Comparisons and logic, for conditions.
  comparison(r, "Less", "a < b", [](I a, I b) { return a < b; });
  comparison(r, "LessEqual", "a <= b", [](I a, I b) { return a <= b; });
  comparison(r, "Greater", "a > b", [](I a, I b) { return a > b; });
  comparison(r, "GreaterEqual", "a >= b", [](I a, I b) { return a >= b; });
  r.add(HandlerSpec{"Equal",
                    {Param{"a", TypeSpec::any(), std::nullopt, {}}, Param{"b", TypeSpec::same_as(0), std::nullopt, {}}},
                    TypeSpec::of(ValueType::Boolean),
                    "a == b, for two values of the same type",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0) == ctx.arg(1)); }});
  r.add(HandlerSpec{"NotEqual",
                    {Param{"a", TypeSpec::any(), std::nullopt, {}}, Param{"b", TypeSpec::same_as(0), std::nullopt, {}}},
                    TypeSpec::of(ValueType::Boolean),
                    "a != b, for two values of the same type",
                    [](CallContext& ctx) { ctx.set_result(ctx.arg(0) != ctx.arg(1)); }});
  r.add("Not", {"value"}, [](bool v) { return !v; }, "logical not");
  r.add("And", {"a", "b"}, [](bool a, bool b) { return a && b; }, "logical and");
  r.add("Or", {"a", "b"}, [](bool a, bool b) { return a || b; }, "logical or");
  r.add("True", {}, [] { return true; }, "always holds: an unconditional transition");

  // Timers and events.
  r.add("WaitFor", {"ms"},
        [](CallContext& ctx, I ms) {
          return std::chrono::duration_cast<std::chrono::milliseconds>(ctx.time_in_state()).count() >= ms;
        },
        "holds once the agent has been ms milliseconds in its current state");
  r.add("ElapsedInState", {"Seconds"},
        [](CallContext& ctx, I seconds) {
          return std::chrono::duration_cast<std::chrono::seconds>(ctx.time_in_state()).count() >= seconds;
        },
        "holds once the agent has been Seconds seconds in its current state");
  r.add("RaiseEvent", {"event"}, [](CallContext& ctx, std::string_view event) { ctx.raise(event); },
        "raises an internal event, delivered to every agent at the next tick");
}

HandlerRegistry HandlerRegistry::with_builtins() {
  HandlerRegistry r;
  add_builtins(r);
  return r;
}

}  // namespace midas::exec
