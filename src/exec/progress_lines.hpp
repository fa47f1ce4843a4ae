#pragma once
// The progress lines `midas exec` prints as a run goes: an observer of the executor, beside the
// trace (TraceWriter) and any other. One line per state entered, per agent ended and per message:
//   [tick 12  0.120 s] Arm: -> Grasp
//   [tick 40  0.400 s] Arm: ends final in Done
//   [tick 13  0.130 s] Arm: [INFO] grasping
//   [tick 13  0.130 s] Arm: log warning: slow
#include <iosfwd>
#include <string>

#include "exec/executor.hpp"

namespace midas::exec {

class ProgressLines final : public ExecutionObserver {
 public:
  // `flush`: flush after every line (a run in real time, watched as it goes).
  ProgressLines(std::ostream& out, bool flush) : out_(out), flush_(flush) {}

  void state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) override;
  void agent_ended(const AgentOutcome& outcome, Duration time) override;
  void message(const Moment& at, std::string_view kind, std::string_view type, std::string_view text) override;

 private:
  void line(const std::string& text);
  std::ostream& out_;
  bool flush_;
};

}  // namespace midas::exec
