#pragma once
// The executor's trace, one JSON object per line (JSON Lines), written by an observer of the run.
// Every value of a line (names, texts, numbers, a handler's arguments) is encoded by nlohmann-json;
// the keys are the format's own and written as they are. Each line goes to the kernel with one
// write() as soon as it is complete, with no user-space buffer in between, so that a process killed
// at any moment leaves every line it had finished and nothing half-written. (That protects against
// a crash of midas, not against a power cut: there is no fsync per line.) The format:
// docs/executor.md, "Trace".
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "exec/executor.hpp"

namespace midas::exec {

class TraceWriter final : public ExecutionObserver {
 public:
  // Creates or truncates `path`; throws std::runtime_error naming the file when it cannot.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter() override;
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Empty while every line was written; else why writing stopped (the run goes on without trace).
  const std::string& error() const { return error_; }

  void run_started(const CompiledScenario& scenario, const ExecOptions& options) override;
  void event_delivered(const Moment& at, std::string_view name, bool external, bool awaited) override;
  void trigger_fired(const Moment& at, std::string_view event, std::string_view condition,
                     std::string_view next) override;
  void entry_refused(const Moment& at, std::string_view refused, std::string_view reason) override;
  void state_entered(std::string_view agent, std::string_view state, std::uint64_t tick, Duration time) override;
  void handler_called(const Moment& at, const CallRecord& call) override;
  void variable_changed(const Moment& at, std::string_view variable, const Value& value,
                        const Value& previous) override;
  void message(const Moment& at, std::string_view kind, std::string_view type, std::string_view text) override;
  void agent_failed(const Moment& at, const CallRecord* call, std::string_view message) override;
  void agent_ended(const AgentOutcome& outcome, Duration time) override;
  void run_ended(const RunResult& result) override;

 private:
  class Line;  // the line being written and nlohmann-json's encoder of its values
  void write();

  int fd_ = -1;
  std::string path_;
  std::string error_;
  std::unique_ptr<Line> line_;
  // The state each agent is in (names of the compiled scenario), for a transition's "from".
  std::vector<std::string_view> agents_, states_;
};

}  // namespace midas::exec
