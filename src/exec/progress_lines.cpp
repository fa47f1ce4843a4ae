#include "exec/progress_lines.hpp"

#include <cstdio>
#include <ostream>

namespace midas::exec {
namespace {

std::string stamp(std::uint64_t tick, Duration time) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[tick %llu  %.3f s] ", static_cast<unsigned long long>(tick),
                std::chrono::duration<double>(time).count());
  return buf;
}

}  // namespace

void ProgressLines::state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) {
  line(stamp(tick, time) + std::string(agent) + ": -> " + std::string(state));
}

void ProgressLines::agent_ended(const AgentOutcome& o, Duration time) {
  std::string text = stamp(o.tick, time) + o.name + ": ends " + std::string(status_name(o.status)) + " in " + o.state;
  if (!o.error.empty()) text += ": " + o.error;
  line(text);
}

void ProgressLines::message(const Moment& at, std::string_view kind, std::string_view type, std::string_view text) {
  std::string head = stamp(at.tick, at.time) + std::string(at.agent);
  if (kind == "log")
    line(head + ": log " + std::string(type) + ": " + std::string(text));
  else
    line(head + ": [" + std::string(type) + "] " + std::string(text));
}

void ProgressLines::line(const std::string& text) {
  out_ << text << '\n';
  if (flush_) out_.flush();
}

}  // namespace midas::exec
