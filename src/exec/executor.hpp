#pragma once
// The automaton executor: runs a compiled scenario tick by tick (docs/executor.md has the rules).
//
//   auto compiled = midas::exec::compile(scenario, handlers);
//   midas::exec::Executor executor(compiled, {.trace_path = "run.jsonl", .observers = {&progress}});
//   std::thread sensor([&] { executor.post_event("Arm_Arrived"); });
//   midas::exec::RunResult r = executor.run();
//   bool ok = r.all_final();
//
// In short: tick 0 starts every agent (AllStates ON_ENTRY, then the initial state's ON_ENTRY).
// At each later tick the events that arrived since the previous tick are delivered, then each
// running agent, by priority, runs AllStates' ON_DO and checks its triggers, then the current
// state's ON_DO and triggers; the first trigger that holds runs its actions and, if it has a
// next state, the transition: ON_EXIT of the state left, ON_ENTRY of the state entered.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "exec/compiled.hpp"
#include "exec/handler.hpp"

namespace midas::exec {

enum class ClockKind {
  Simulated,  // tick k happens at time k * tick_period, as fast as the machine goes; deterministic
  RealTime,   // a tick every tick_period of wall-clock time (and sooner when an event arrives)
};

// Refused: the entry check (ExecOptions::entry_check) would not let it into its next state.
enum class AgentStatus { Running, Final, Failed, Stopped, Refused };
std::string_view status_name(AgentStatus s);  // "running", "final", "failed", "stopped", "refused"

struct AgentOutcome {
  std::string name;
  AgentStatus status = AgentStatus::Running;
  std::string state;        // the state it is in or ended in
  std::uint64_t tick = 0;   // when it ended (or the last tick, while running)
  std::string error;        // AgentStatus::Failed: which handler failed and why; Refused: the check's reason
  std::string refused;      // AgentStatus::Refused: the state it was not let into
};

enum class EndReason { AllAgentsEnded, StopRequested, TickLimit };
std::string_view reason_name(EndReason r);

struct RunResult {
  EndReason reason = EndReason::AllAgentsEnded;
  std::uint64_t ticks = 0;        // the last tick run (tick 0 is the start)
  Duration time{0};               // its time
  std::uint64_t transitions = 0;  // state changes caused by triggers
  std::uint64_t calls = 0;        // handler calls
  std::uint64_t events = 0;       // events delivered (internal and external)
  std::vector<AgentOutcome> agents;  // in stepping order
  std::string trace_error;        // empty when the whole trace was written
  bool all_final() const;         // every agent reached a final state
};

struct ExecOptions;
class TraceWriter;

// Where something happened: the tick, its time, the agent and the state whose handler or trigger
// it was (AllStates or the current one). Empty names: none (an event belongs to no agent; a
// transition's state is its `to`).
struct Moment {
  std::uint64_t tick = 0;
  Duration time{0};
  std::string_view agent;
  std::string_view state;
};

// A handler call that returned, as an observer sees it.
struct CallRecord {
  Category category;
  const HandlerSpec& handler;
  std::span<const Value* const> args;  // in the order of handler.params
  const Value* result = nullptr;       // nullptr: the handler declares none
  std::string_view into;               // the variable the result is stored into; empty: none
};

// Told what happens, on the executor's thread, as it happens: the trace (TraceWriter), the
// progress lines (ProgressLines), the robot's display, tests. An executor takes any number
// (ExecOptions::observers, Executor::add_observer), each told everything in the order given, as
// BehaviorTree.CPP's loggers are; none may throw.
// Every method has an empty default, so an observer overrides only what it needs.
class ExecutionObserver {
 public:
  virtual ~ExecutionObserver() = default;
  // Tick 0, before any handler runs.
  virtual void run_started(const CompiledScenario& /*scenario*/, const ExecOptions& /*options*/) {}
  // Each event of a tick, as it is delivered; `awaited`: some trigger of the scenario waits for it.
  virtual void event_delivered(const Moment& /*at*/, std::string_view /*name*/, bool /*external*/,
                               bool /*awaited*/) {}
  // A trigger holds: `event` names the event it waited for, else `condition` names its handler;
  // `next` is the state it leads to, empty when it stays.
  virtual void trigger_fired(const Moment& /*at*/, std::string_view /*event*/, std::string_view /*condition*/,
                             std::string_view /*next*/) {}
  // The entry check kept the agent out of `refused` (at.state: where it stays, empty at the start).
  virtual void entry_refused(const Moment& /*at*/, std::string_view /*refused*/, std::string_view /*reason*/) {}
  // The agent entered `state`, before its ON_ENTRY runs.
  virtual void state_entered(std::string_view /*agent*/, std::string_view /*state*/, std::uint64_t /*tick*/,
                             Duration /*time*/) {}
  virtual void handler_called(const Moment& /*at*/, const CallRecord& /*call*/) {}
  // A call's result changed a variable (an unchanged value is not told).
  virtual void variable_changed(const Moment& /*at*/, std::string_view /*variable*/, const Value& /*value*/,
                                const Value& /*previous*/) {}
  // kind is "display" (DisplayMessage: type INFO, HIGH, ...) or "log" (Log: level info, warning, ...).
  virtual void message(const Moment& /*at*/, std::string_view /*kind*/, std::string_view /*type*/,
                       std::string_view /*text*/) {}
  // A handler (or the executor) failed the agent; `call` is the handler running then, if any.
  virtual void agent_failed(const Moment& /*at*/, const CallRecord* /*call*/, std::string_view /*message*/) {}
  virtual void agent_ended(const AgentOutcome& /*outcome*/, Duration /*time*/) {}
  virtual void run_ended(const RunResult& /*result*/) {}
};

struct ExecOptions {
  ClockKind clock = ClockKind::Simulated;
  Duration tick_period = std::chrono::milliseconds(10);
  // Real time only: an external event starts a tick at once instead of waiting for the period.
  bool wake_on_event = true;
  std::uint64_t max_ticks = 0;  // stop after this many ticks (not counting tick 0); 0: no limit
  std::string trace_path;       // JSON Lines trace (a TraceWriter, told first); empty: none
  std::vector<ExecutionObserver*> observers;  // told in this order; each must outlive the run
  // Asked before an agent enters a state, before the state it leaves runs ON_EXIT: an empty answer
  // lets it in; any other is the reason it may not enter, and the agent ends where it is, refused,
  // without running the refused state's handlers. The supervisor checks each action's
  // preconditions against the world as now believed here, so that a doomed motion never starts.
  std::function<std::string(std::string_view agent, std::string_view state)> entry_check;
};

class Executor {
 public:
  // `scenario` must outlive the executor. Throws std::invalid_argument for a non-positive tick
  // period and std::runtime_error when the trace file cannot be created.
  explicit Executor(const CompiledScenario& scenario, ExecOptions options = {});
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  // --- Thread-safe: components call these from their own threads.
  // An external event, delivered at the next tick. A name no trigger waits for is traced and dropped.
  void post_event(std::string_view name);
  // Ends the run at the next tick boundary: agents still running leave their current state and
  // AllStates (ON_EXIT) and end as stopped. Only sets an atomic flag, so a signal handler may call it.
  void request_stop();

  // An external event posted at a given time of the run: the first tick whose time reaches `at`
  // receives it. With the simulated clock this makes runs with external events reproducible.
  void schedule_event(std::string_view name, Duration at);

  // --- From the executor's thread, before the run or between ticks (never from an observer's
  // callback): the observers told after ExecOptions' ones. One added after the start is told from
  // the next tick on; it has missed run_started.
  void add_observer(ExecutionObserver& observer);
  // False when `observer` was not there.
  bool remove_observer(ExecutionObserver& observer);

  // Runs until every agent has ended, a stop request, or max_ticks.
  RunResult run();
  // One tick (the first call is tick 0, the start). False once the run is over. With the real-time
  // clock it first waits for the tick's time (or, with wake_on_event, for a posted event).
  bool step();
  bool finished() const { return finished_; }

  // --- Inspection, from the executor's thread or after the run.
  RunResult result() const;
  const Value& variable(std::string_view name) const;  // throws std::out_of_range for an unknown name
  std::string_view state_of(std::string_view agent) const;
  AgentStatus status_of(std::string_view agent) const;
  std::uint64_t tick() const { return tick_; }
  Duration now() const { return now_; }

 private:
  friend class CallContext;

  struct AgentRun {
    std::uint32_t agent = 0;        // index into scenario_.agents
    std::uint32_t state = kNone;    // current state
    std::uint32_t all_states = kNone;
    Duration entered_at{0};
    AgentStatus status = AgentStatus::Running;
    std::uint64_t ended_tick = 0;
    std::string error;
    std::string refused;  // the state the entry check refused
  };
  struct PendingEvent {
    std::uint32_t id = kNone;  // index into scenario_.events, or kNone for a name no trigger waits for
    bool external = true;
    const std::string* name = nullptr;  // stable: scenario_.events or extra_names_
  };
  struct ScheduledEvent {
    Duration at;
    PendingEvent event;
  };

  void start();
  void advance_clock();
  void wait_for_next_tick();
  void deliver_events();
  void step_agent(AgentRun& a);
  std::uint32_t check_triggers(const CompiledState& s, std::uint32_t owner, AgentRun& a, std::size_t& slot);
  void fire(std::uint32_t trigger, std::uint32_t owner, AgentRun& a, std::size_t slot);
  void transition(AgentRun& a, std::uint32_t target);       // leaves the current state, then enters
  void transition_into(AgentRun& a, std::uint32_t target);  // enters (ends the agent on a final state)
  bool refuse_entry(AgentRun& a, std::uint32_t target);     // asks the entry check; ends the agent if refused
  void run_calls(Span calls, std::uint32_t owner, AgentRun& a);
  bool invoke(std::uint32_t call, std::uint32_t owner, AgentRun& a);
  void store(std::uint32_t var, std::uint32_t owner, AgentRun& a);
  void end_agent(AgentRun& a, AgentStatus status);
  void leave(AgentRun& a);
  void fail_agent(AgentRun& a, std::string what);
  void stop_all();
  void finish(EndReason reason);
  PendingEvent make_event(std::string_view name, bool external);  // locks queue_mutex_ for new names

  Moment moment(const AgentRun& a, std::uint32_t state) const;
  void tell_ended(const AgentRun& a);
  AgentOutcome outcome(const AgentRun& a) const;

  // CallContext services
  void raise(std::string_view event);
  void message(std::string_view kind, std::string_view type, std::string_view text);

  const CompiledScenario& scenario_;
  ExecOptions options_;
  std::unique_ptr<TraceWriter> trace_;
  std::vector<ExecutionObserver*> observers_;  // the trace first, then options_.observers, then the added

  std::vector<Value> variables_;
  std::vector<const Value*> arg_values_;  // per compiled argument: the literal or the variable it reads
  std::vector<AgentRun> agents_;
  Value scratch_;  // where a call's result lands before it is stored or tested
  CallContext ctx_;
  std::uint32_t owner_ = kNone;  // the state (current or AllStates) whose call is running
  std::uint32_t running_call_ = kNone;

  std::uint64_t tick_ = 0;
  Duration now_{0};
  bool started_ = false;
  bool finished_ = false;
  EndReason reason_ = EndReason::AllAgentsEnded;
  std::uint64_t transitions_ = 0;
  std::uint64_t calls_ = 0;
  std::uint64_t events_ = 0;
  std::size_t running_ = 0;

  std::vector<PendingEvent> pending_;  // delivered this tick
  std::vector<PendingEvent> raised_;   // internal, raised during this tick, for the next
  std::vector<ScheduledEvent> scheduled_;  // sorted by time
  std::size_t next_scheduled_ = 0;

  std::chrono::steady_clock::time_point started_at_;
  std::chrono::steady_clock::time_point next_deadline_;

  std::atomic<bool> stop_{false};
  std::atomic<bool> has_posted_{false};
  std::mutex queue_mutex_;  // guards posted_, extra_names_, extra_ids_
  std::condition_variable queue_cv_;
  std::vector<PendingEvent> posted_;
  std::deque<std::string> extra_names_;
  std::unordered_map<std::string, const std::string*, StringHash, std::equal_to<>> extra_ids_;
};

}  // namespace midas::exec
