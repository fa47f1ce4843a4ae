#include "exec/trace_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace midas::exec {

using Json = nlohmann::json;

// One trace line, written field by field into a buffer kept for the writer's life. Every value is
// encoded by nlohmann-json's serializer, the one Json::dump() uses, held here together with two
// reusable values so that, once the buffers have grown, a line costs no allocation: building a
// Json object per line halved the traced run's speed. Keys are the format's constants (plain
// ASCII, written as they are), except the names of a call's arguments, which are encoded.
class TraceWriter::Line {
 public:
  std::string text;

  void begin(std::uint64_t tick, Duration time, std::string_view kind) {
    text.clear();
    text += "{\"tick\":";
    integer(tick);
    key("time");
    seconds(time);
    key("kind");
    string(kind);
  }
  // With the agent, and the state when there is one.
  void begin(const Moment& at, std::string_view kind) {
    begin(at.tick, at.time, kind);
    field("agent", at.agent);
    if (!at.state.empty()) field("state", at.state);
  }
  void end() { text += "}\n"; }

  void key(std::string_view k) {
    text += ",\"";
    text += k;
    text += "\":";
  }
  void field(std::string_view k, std::string_view value) {
    key(k);
    string(value);
  }
  void flag(std::string_view k, bool value) {
    key(k);
    text += value ? "true" : "false";
  }
  void null() { text += "null"; }

  void string(std::string_view s) {
    string_.get_ref<std::string&>().assign(s.data(), s.size());
    encode(string_);
  }
  template <typename Integer>
  void integer(Integer n) {
    scalar_ = n;
    encode(scalar_);
  }
  // A whole number as an integer ("3", not nlohmann's "3.0"), as the trace has always written it;
  // NaN and infinities as null, as nlohmann writes them.
  void number(double x) {
    if (std::isfinite(x) && x == std::trunc(x) && std::fabs(x) < 9007199254740992.0 && !(x == 0 && std::signbit(x)))
      scalar_ = static_cast<std::int64_t>(x);
    else
      scalar_ = x;
    encode(scalar_);
  }
  void seconds(Duration d) { number(static_cast<double>(d.count()) / 1e9); }
  void value(const Value& v) {
    switch (v.index()) {
      case 0: integer(std::get<std::int64_t>(v)); break;
      case 1: text += std::get<bool>(v) ? "true" : "false"; break;
      case 2: string(std::get<std::string>(v)); break;
      default: {
        text += '[';
        bool first = true;
        for (double x : std::get<Vector>(v)) {
          if (!first) text += ',';
          first = false;
          number(x);
        }
        text += ']';
      }
    }
  }

 private:
  // Malformed UTF-8 in a handler's text becomes U+FFFD: the line stays readable JSON.
  void encode(const Json& v) { encoder_.dump(v, /*pretty_print=*/false, /*ensure_ascii=*/false, 0); }

  Json string_ = std::string();
  Json scalar_;
  nlohmann::detail::serializer<Json> encoder_{nlohmann::detail::output_adapter<char, std::string>(text), ' ',
                                               Json::error_handler_t::replace};
};

TraceWriter::TraceWriter(const std::string& path) : path_(path), line_(std::make_unique<Line>()) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot write trace: " + std::strerror(errno));
  line_->text.reserve(512);
}

TraceWriter::~TraceWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TraceWriter::write() {
  line_->end();
  if (fd_ < 0) return;
  const char* p = line_->text.data();
  std::size_t left = line_->text.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = path_ + ": trace write failed: " + std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      return;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void TraceWriter::run_started(const CompiledScenario& scenario, const ExecOptions& options) {
  Line& l = *line_;
  l.begin(0, Duration::zero(), "run_start");
  l.field("scenario", scenario.name);
  l.field("clock", options.clock == ClockKind::Simulated ? "simulated" : "real time");
  l.key("tick_period");
  l.seconds(options.tick_period);
  l.key("agents");
  l.text += '[';
  agents_.clear();
  for (const CompiledAgent& ag : scenario.agents) {
    if (!agents_.empty()) l.text += ',';
    l.text += "{\"name\":";
    l.string(ag.name);
    l.field("sequence", scenario.sequences[ag.sequence].name);
    l.key("priority");
    l.integer(ag.priority);
    l.text += '}';
    agents_.push_back(ag.name);
  }
  l.text += ']';
  states_.assign(agents_.size(), std::string_view());
  write();
}

void TraceWriter::event_delivered(const Moment& at, std::string_view name, bool external, bool awaited) {
  Line& l = *line_;
  l.begin(at.tick, at.time, "event");
  l.field("name", name);
  l.field("source", external ? "external" : "internal");
  if (!awaited) l.flag("awaited", false);  // no trigger of the scenario waits for it
  write();
}

void TraceWriter::trigger_fired(const Moment& at, std::string_view event, std::string_view condition,
                                std::string_view next) {
  Line& l = *line_;
  l.begin(at, "trigger");
  if (!event.empty()) {
    l.field("on", "event");
    l.field("event", event);
  } else {
    l.field("on", "condition");
    l.field("handler", condition);
  }
  l.key("next");
  if (next.empty())
    l.null();
  else
    l.string(next);
  write();
}

void TraceWriter::entry_refused(const Moment& at, std::string_view refused, std::string_view reason) {
  Line& l = *line_;
  l.begin(at, "refused");
  l.field("refused", refused);
  l.field("reason", reason);
  write();
}

void TraceWriter::state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) {
  std::string_view* from = nullptr;
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i] == agent) from = &states_[i];
  Line& l = *line_;
  l.begin(tick, time, "transition");
  l.field("agent", agent);
  l.key("from");
  if (from && !from->empty())
    l.string(*from);
  else
    l.null();
  l.field("to", state);
  if (from) *from = state;
  write();
}

void TraceWriter::handler_called(const Moment& at, const CallRecord& call) {
  Line& l = *line_;
  l.begin(at, "call");
  l.field("category", category_name(call.category));
  l.field("handler", call.handler.name);
  l.key("args");
  l.text += '{';
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    if (i > 0) l.text += ',';
    l.string(call.handler.params[i].name);
    l.text += ':';
    l.value(*call.args[i]);
  }
  l.text += '}';
  if (call.result) {
    l.key("result");
    l.value(*call.result);
  }
  if (!call.into.empty()) l.field("into", call.into);
  write();
}

void TraceWriter::variable_changed(const Moment& at, std::string_view variable, const Value& value,
                                   const Value& previous) {
  Line& l = *line_;
  l.begin(at, "set");
  l.field("variable", variable);
  l.key("value");
  l.value(value);
  l.key("previous");
  l.value(previous);
  write();
}

void TraceWriter::message(const Moment& at, std::string_view kind, std::string_view type, std::string_view text) {
  Line& l = *line_;
  l.begin(at, kind);
  l.field(kind == "log" ? "level" : "type", type);
  l.field("message", text);
  write();
}

void TraceWriter::agent_failed(const Moment& at, const CallRecord* call, std::string_view message) {
  Line& l = *line_;
  l.begin(at, "error");
  if (call) {
    l.field("category", category_name(call->category));
    l.field("handler", call->handler.name);
  }
  l.field("message", message);
  write();
}

void TraceWriter::agent_ended(const AgentOutcome& outcome, Duration time) {
  Line& l = *line_;
  l.begin({outcome.tick, time, outcome.name, outcome.state}, "agent_end");
  l.field("status", status_name(outcome.status));
  if (!outcome.error.empty()) l.field("error", outcome.error);
  write();
}

void TraceWriter::run_ended(const RunResult& result) {
  Line& l = *line_;
  l.begin(result.ticks, result.time, "run_end");
  l.field("reason", reason_name(result.reason));
  l.key("transitions");
  l.integer(result.transitions);
  l.key("calls");
  l.integer(result.calls);
  l.flag("all_final", result.all_final());
  write();
}

}  // namespace midas::exec
