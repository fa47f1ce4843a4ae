#include "exec/executor.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "exec/trace_writer.hpp"

namespace midas::exec {

std::string_view status_name(AgentStatus s) {
  switch (s) {
    case AgentStatus::Running: return "running";
    case AgentStatus::Final: return "final";
    case AgentStatus::Failed: return "failed";
    case AgentStatus::Stopped: return "stopped";
    case AgentStatus::Refused: return "refused";
  }
  return "?";
}

std::string_view reason_name(EndReason r) {
  switch (r) {
    case EndReason::AllAgentsEnded: return "all agents ended";
    case EndReason::StopRequested: return "stop requested";
    case EndReason::TickLimit: return "tick limit reached";
  }
  return "?";
}

bool RunResult::all_final() const {
  return std::all_of(agents.begin(), agents.end(), [](const AgentOutcome& a) { return a.status == AgentStatus::Final; });
}

// ---------------------------------------------------------------------------------------------
// CallContext: the executor's services, seen from a handler.

const Value& CallContext::arg(std::string_view name) const {
  const HandlerSpec& h = executor_->scenario_.handlers[executor_->scenario_.calls[call_].handler];
  for (std::size_t i = 0; i < h.params.size(); ++i)
    if (h.params[i].name == name) return *args_[i];
  throw HandlerError("handler '" + h.name + "' declares no parameter '" + std::string(name) + "'");
}

void CallContext::bad_argument(std::size_t i) const {
  const HandlerSpec& h = executor_->scenario_.handlers[executor_->scenario_.calls[call_].handler];
  std::string name = i < h.params.size() ? h.params[i].name : std::to_string(i);
  if (i >= arg_count_) throw HandlerError("handler '" + h.name + "' read argument " + name + " it does not have");
  throw HandlerError("handler '" + h.name + "' read argument '" + name + "' as another type than its " +
                     std::string(type_label(scenario::type_of(*args_[i]))));
}

Duration CallContext::now() const { return executor_->now_; }
std::uint64_t CallContext::tick() const { return executor_->tick_; }
Duration CallContext::time_in_state() const { return executor_->now_ - executor_->agents_[agent_].entered_at; }
std::string_view CallContext::agent() const {
  return executor_->scenario_.agents[executor_->agents_[agent_].agent].name;
}
std::string_view CallContext::state() const { return executor_->scenario_.states[executor_->agents_[agent_].state].name; }
std::string_view CallContext::handler() const {
  return executor_->scenario_.handlers[executor_->scenario_.calls[call_].handler].name;
}
void CallContext::raise(std::string_view event) { executor_->raise(event); }
void CallContext::display(std::string_view message, std::string_view type) {
  executor_->message("display", type, message);
}
void CallContext::log(std::string_view message, std::string_view level) { executor_->message("log", level, message); }
void CallContext::request_stop() { executor_->request_stop(); }

// ---------------------------------------------------------------------------------------------

Executor::Executor(const CompiledScenario& scenario, ExecOptions options)
    : scenario_(scenario), options_(std::move(options)) {
  if (options_.tick_period <= Duration::zero()) throw std::invalid_argument("the tick period must be positive");
  if (!options_.trace_path.empty()) {
    trace_ = std::make_unique<TraceWriter>(options_.trace_path);
    observers_.push_back(trace_.get());
  }
  for (ExecutionObserver* o : options_.observers)
    if (o) observers_.push_back(o);
  variables_.reserve(scenario_.variables.size());
  for (const auto& v : scenario_.variables) variables_.push_back(v.initial);
  arg_values_.reserve(scenario_.args.size());
  for (const ArgSource& a : scenario_.args)
    arg_values_.push_back(a.variable ? &variables_[a.index] : &scenario_.literals[a.index]);
  agents_.resize(scenario_.agents.size());
  for (std::uint32_t i = 0; i < agents_.size(); ++i) agents_[i].agent = i;
  ctx_.executor_ = this;
  pending_.reserve(16);
  raised_.reserve(16);
  posted_.reserve(16);
}

Executor::~Executor() = default;

void Executor::post_event(std::string_view name) {
  PendingEvent e = make_event(name, true);
  {
    std::lock_guard lock(queue_mutex_);
    posted_.push_back(e);
    has_posted_.store(true, std::memory_order_release);
  }
  queue_cv_.notify_one();
}

void Executor::request_stop() { stop_.store(true, std::memory_order_relaxed); }

void Executor::schedule_event(std::string_view name, Duration at) {
  ScheduledEvent s{at, make_event(name, true)};
  auto pos = std::upper_bound(scheduled_.begin() + static_cast<std::ptrdiff_t>(next_scheduled_), scheduled_.end(), at,
                              [](Duration t, const ScheduledEvent& e) { return t < e.at; });
  scheduled_.insert(pos, s);
}

Executor::PendingEvent Executor::make_event(std::string_view name, bool external) {
  std::uint32_t id = scenario_.find_event(name);
  if (id != kNone) return {id, external, &scenario_.events[id]};
  // A name no trigger waits for: kept (once) only so that the trace can name it.
  std::lock_guard lock(queue_mutex_);
  auto it = extra_ids_.find(name);
  if (it == extra_ids_.end()) {
    extra_names_.emplace_back(name);
    it = extra_ids_.emplace(extra_names_.back(), &extra_names_.back()).first;
  }
  return {kNone, external, it->second};
}

void Executor::raise(std::string_view event) { raised_.push_back(make_event(event, false)); }

RunResult Executor::run() {
  while (!finished_) step();
  return result();
}

bool Executor::step() {
  if (finished_) return false;
  if (!started_) {
    start();
    return !finished_;
  }
  // Real time: every caller of step() (run(), the supervisor's loop) waits for the tick here,
  // rather than spinning through ticks as fast as it can.
  if (options_.clock == ClockKind::RealTime) wait_for_next_tick();
  if (stop_.load(std::memory_order_relaxed)) {
    stop_all();
    finish(EndReason::StopRequested);
    return false;
  }
  ++tick_;
  advance_clock();
  deliver_events();
  for (AgentRun& a : agents_)
    if (a.status == AgentStatus::Running) step_agent(a);
  if (running_ == 0) {
    finish(EndReason::AllAgentsEnded);
  } else if (stop_.load(std::memory_order_relaxed)) {
    stop_all();
    finish(EndReason::StopRequested);
  } else if (options_.max_ticks != 0 && tick_ >= options_.max_ticks) {
    finish(EndReason::TickLimit);
  }
  return !finished_;
}

void Executor::advance_clock() {
  if (options_.clock == ClockKind::Simulated)
    now_ = options_.tick_period * static_cast<std::int64_t>(tick_);
  else
    now_ = std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now() - started_at_);
}

void Executor::wait_for_next_tick() {
  {
    std::unique_lock lock(queue_mutex_);
    queue_cv_.wait_until(lock, next_deadline_, [&] {
      return stop_.load(std::memory_order_relaxed) || (options_.wake_on_event && !posted_.empty());
    });
  }
  // A tick woken early by an event leaves the periodic schedule as it was; a tick that comes
  // late moves it, rather than running the missed ticks in a burst.
  auto now = std::chrono::steady_clock::now();
  if (now >= next_deadline_) {
    next_deadline_ += options_.tick_period;
    if (next_deadline_ <= now) next_deadline_ = now + options_.tick_period;
  }
}

void Executor::start() {
  started_ = true;
  tick_ = 0;
  now_ = Duration::zero();
  started_at_ = std::chrono::steady_clock::now();
  next_deadline_ = started_at_ + options_.tick_period;
  for (ExecutionObserver* o : observers_) o->run_started(scenario_, options_);
  running_ = agents_.size();
  for (AgentRun& a : agents_) {
    const CompiledSequence& seq = scenario_.sequences[scenario_.agents[a.agent].sequence];
    a.state = seq.initial;
    a.all_states = seq.all_states;
    a.entered_at = now_;
    try {
      if (a.all_states != kNone) run_calls(scenario_.states[a.all_states].on_entry, a.all_states, a);
      a.state = kNone;  // entering from nowhere
      if (!refuse_entry(a, seq.initial)) transition_into(a, seq.initial);
    } catch (const std::exception& e) {
      if (a.state == kNone) a.state = seq.initial;
      fail_agent(a, e.what());
    } catch (...) {
      if (a.state == kNone) a.state = seq.initial;
      fail_agent(a, "unknown exception");
    }
  }
  if (running_ == 0) finish(EndReason::AllAgentsEnded);
}

void Executor::deliver_events() {
  pending_.clear();
  pending_.swap(raised_);  // internal events first, in the order raised
  if (has_posted_.load(std::memory_order_acquire)) {
    std::lock_guard lock(queue_mutex_);
    pending_.insert(pending_.end(), posted_.begin(), posted_.end());
    posted_.clear();
    has_posted_.store(false, std::memory_order_relaxed);
  }
  while (next_scheduled_ < scheduled_.size() && scheduled_[next_scheduled_].at <= now_)
    pending_.push_back(scheduled_[next_scheduled_++].event);
  events_ += pending_.size();
  if (!observers_.empty()) {
    const Moment at{tick_, now_, {}, {}};
    for (const PendingEvent& e : pending_)
      for (ExecutionObserver* o : observers_) o->event_delivered(at, *e.name, e.external, e.id != kNone);
  }
}

void Executor::step_agent(AgentRun& a) {
  try {
    std::size_t consumed = static_cast<std::size_t>(-1);
    if (a.all_states != kNone) {
      const std::uint32_t all = a.all_states;
      const CompiledState& s = scenario_.states[all];
      run_calls(s.on_do, all, a);
      std::uint32_t t = check_triggers(s, all, a, consumed);
      if (t != kNone) {
        fire(t, all, a, consumed);
        // A transition from AllStates preempts the current state for this tick.
        if (scenario_.triggers[t].next_state != kNone || a.status != AgentStatus::Running) return;
      }
    }
    const std::uint32_t current = a.state;
    const CompiledState& s = scenario_.states[current];
    run_calls(s.on_do, current, a);
    std::size_t slot = consumed;
    std::uint32_t t = check_triggers(s, current, a, slot);
    if (t != kNone) fire(t, current, a, slot);
  } catch (const std::exception& e) {
    fail_agent(a, e.what());
  } catch (...) {
    fail_agent(a, "unknown exception");
  }
}

// The first trigger of `s` that holds, or kNone. On entry `slot` is the pending event this agent
// already used this tick (by an AllStates trigger); on exit, the one the trigger found used.
std::uint32_t Executor::check_triggers(const CompiledState& s, std::uint32_t owner, AgentRun& a, std::size_t& slot) {
  const std::uint32_t end = s.triggers.first + s.triggers.count;
  for (std::uint32_t i = s.triggers.first; i < end; ++i) {
    const CompiledTrigger& t = scenario_.triggers[i];
    if (t.on_event) {
      for (std::size_t k = 0; k < pending_.size(); ++k) {
        if (pending_[k].id == t.event && k != slot) {
          slot = k;
          return i;
        }
      }
    } else if (invoke(t.condition, owner, a)) {
      return i;
    }
  }
  return kNone;
}

void Executor::fire(std::uint32_t trigger, std::uint32_t owner, AgentRun& a, std::size_t slot) {
  const CompiledTrigger& t = scenario_.triggers[trigger];
  if (!observers_.empty()) {
    const Moment at = moment(a, owner);
    std::string_view event = t.on_event ? std::string_view(*pending_[slot].name) : std::string_view();
    std::string_view condition =
        t.on_event ? std::string_view() : std::string_view(scenario_.handlers[scenario_.calls[t.condition].handler].name);
    std::string_view next = t.next_state != kNone ? std::string_view(scenario_.states[t.next_state].name) : std::string_view();
    for (ExecutionObserver* o : observers_) o->trigger_fired(at, event, condition, next);
  }
  run_calls(t.actions, owner, a);
  if (t.next_state != kNone && a.status == AgentStatus::Running) transition(a, t.next_state);
}

void Executor::transition(AgentRun& a, std::uint32_t target) {
  if (refuse_entry(a, target)) return;
  run_calls(scenario_.states[a.state].on_exit, a.state, a);
  ++transitions_;
  transition_into(a, target);
}

bool Executor::refuse_entry(AgentRun& a, std::uint32_t target) {
  if (!options_.entry_check) return false;
  const std::string& state = scenario_.states[target].name;
  std::string why = options_.entry_check(scenario_.agents[a.agent].name, state);
  if (why.empty()) return false;
  for (ExecutionObserver* o : observers_) o->entry_refused(moment(a, a.state), state, why);
  a.error = std::move(why);
  a.refused = state;
  end_agent(a, AgentStatus::Refused);
  return true;
}

void Executor::transition_into(AgentRun& a, std::uint32_t target) {
  a.state = target;
  a.entered_at = now_;
  const CompiledState& s = scenario_.states[target];
  for (ExecutionObserver* o : observers_) o->state_entered(scenario_.agents[a.agent].name, s.name, tick_, now_);
  run_calls(s.on_entry, target, a);
  if (s.kind == scenario::StateKind::Final) end_agent(a, AgentStatus::Final);
}

void Executor::run_calls(Span calls, std::uint32_t owner, AgentRun& a) {
  const std::uint32_t end = calls.first + calls.count;
  for (std::uint32_t i = calls.first; i < end; ++i) invoke(i, owner, a);
}

bool Executor::invoke(std::uint32_t call, std::uint32_t owner, AgentRun& a) {
  const CompiledCall& c = scenario_.calls[call];
  running_call_ = call;
  owner_ = owner;
  ctx_.args_ = arg_values_.data() + c.args.first;
  ctx_.arg_count_ = c.args.count;
  ctx_.result_ = &scratch_;
  ctx_.has_result_ = false;
  ctx_.category_ = c.category;
  ctx_.call_ = call;
  ctx_.agent_ = static_cast<std::uint32_t>(&a - agents_.data());
  scenario_.handlers[c.handler].fn(ctx_);
  ++calls_;
  bool holds = false;
  if (c.has_result) {
    if (!ctx_.has_result_) throw HandlerError("returned no result although it declares one");
    if (scratch_.index() != static_cast<std::size_t>(c.result_type))
      throw HandlerError("returned " + std::string(type_label(scenario::type_of(scratch_))) + " instead of " +
                         std::string(type_label(c.result_type)));
    if (const bool* b = std::get_if<bool>(&scratch_)) holds = *b;
  }
  if (!observers_.empty()) {
    const CallRecord record{c.category, scenario_.handlers[c.handler],
                            std::span<const Value* const>(arg_values_.data() + c.args.first, c.args.count),
                            c.has_result ? &scratch_ : nullptr,
                            c.result_var != kNone ? std::string_view(scenario_.variables[c.result_var].name)
                                                  : std::string_view()};
    const Moment at = moment(a, owner);
    for (ExecutionObserver* o : observers_) o->handler_called(at, record);
  }
  if (c.result_var != kNone) store(c.result_var, owner, a);
  running_call_ = kNone;
  return holds;
}

void Executor::store(std::uint32_t var, std::uint32_t owner, AgentRun& a) {
  Value& v = variables_[var];
  if (!observers_.empty() && v != scratch_) {
    const Moment at = moment(a, owner);
    for (ExecutionObserver* o : observers_) o->variable_changed(at, scenario_.variables[var].name, scratch_, v);
  }
  // A swap, not a move: the scratch keeps the old value's storage for the next string result.
  std::swap(v, scratch_);
}

void Executor::leave(AgentRun& a) {
  if (a.state != kNone) run_calls(scenario_.states[a.state].on_exit, a.state, a);
  if (a.all_states != kNone) run_calls(scenario_.states[a.all_states].on_exit, a.all_states, a);
}

void Executor::end_agent(AgentRun& a, AgentStatus status) {
  leave(a);
  a.status = status;
  a.ended_tick = tick_;
  --running_;
  tell_ended(a);
}

void Executor::fail_agent(AgentRun& a, std::string what) {
  if (a.status != AgentStatus::Running) return;
  std::string where;
  if (running_call_ != kNone) {
    const CompiledCall& c = scenario_.calls[running_call_];
    where = "state '" + scenario_.states[owner_].name + "', " + std::string(category_name(c.category)) +
            " handler '" + scenario_.handlers[c.handler].name + "': ";
  }
  a.status = AgentStatus::Failed;
  a.ended_tick = tick_;
  a.error = where + what;
  --running_;
  if (!observers_.empty()) {
    const Moment at = moment(a, running_call_ != kNone ? owner_ : a.state);
    std::optional<CallRecord> call;
    if (running_call_ != kNone) {
      const CompiledCall& c = scenario_.calls[running_call_];
      call.emplace(CallRecord{c.category, scenario_.handlers[c.handler],
                              std::span<const Value* const>(arg_values_.data() + c.args.first, c.args.count),
                              nullptr, std::string_view()});
    }
    for (ExecutionObserver* o : observers_) o->agent_failed(at, call ? &*call : nullptr, what);
  }
  running_call_ = kNone;
  tell_ended(a);
}

void Executor::stop_all() {
  for (AgentRun& a : agents_) {
    if (a.status != AgentStatus::Running) continue;
    try {
      end_agent(a, AgentStatus::Stopped);
    } catch (const std::exception& e) {
      fail_agent(a, e.what());
    } catch (...) {
      fail_agent(a, "unknown exception");
    }
  }
}

void Executor::finish(EndReason reason) {
  finished_ = true;
  reason_ = reason;
  if (!observers_.empty()) {
    const RunResult r = result();
    for (ExecutionObserver* o : observers_) o->run_ended(r);
  }
}

void Executor::message(std::string_view kind, std::string_view type, std::string_view text) {
  const AgentRun& a = agents_[ctx_.agent_];
  const Moment at = moment(a, owner_);
  for (ExecutionObserver* o : observers_) o->message(at, kind, type, text);
}

void Executor::add_observer(ExecutionObserver& observer) { observers_.push_back(&observer); }

bool Executor::remove_observer(ExecutionObserver& observer) {
  auto it = std::find(observers_.begin(), observers_.end(), &observer);
  if (it == observers_.end()) return false;
  observers_.erase(it);
  return true;
}

Moment Executor::moment(const AgentRun& a, std::uint32_t state) const {
  return {tick_, now_, scenario_.agents[a.agent].name,
          state != kNone ? std::string_view(scenario_.states[state].name) : std::string_view()};
}

void Executor::tell_ended(const AgentRun& a) {
  if (observers_.empty()) return;
  const AgentOutcome o = outcome(a);
  for (ExecutionObserver* obs : observers_) obs->agent_ended(o, now_);
}

AgentOutcome Executor::outcome(const AgentRun& a) const {
  AgentOutcome o;
  o.name = scenario_.agents[a.agent].name;
  o.status = a.status;
  o.state = a.state != kNone ? scenario_.states[a.state].name : std::string();
  o.tick = a.status == AgentStatus::Running ? tick_ : a.ended_tick;
  o.error = a.error;
  o.refused = a.refused;
  return o;
}

RunResult Executor::result() const {
  RunResult r;
  r.reason = reason_;
  r.ticks = tick_;
  r.time = now_;
  r.transitions = transitions_;
  r.calls = calls_;
  r.events = events_;
  for (const AgentRun& a : agents_) r.agents.push_back(outcome(a));
  if (trace_) r.trace_error = trace_->error();
  return r;
}

const Value& Executor::variable(std::string_view name) const {
  std::uint32_t i = scenario_.find_variable(name);
  if (i == kNone) throw std::out_of_range("no variable '" + std::string(name) + "'");
  return variables_[i];
}

std::string_view Executor::state_of(std::string_view agent) const {
  for (const AgentRun& a : agents_)
    if (scenario_.agents[a.agent].name == agent)
      return a.state != kNone ? std::string_view(scenario_.states[a.state].name) : std::string_view();
  throw std::out_of_range("no agent '" + std::string(agent) + "'");
}

AgentStatus Executor::status_of(std::string_view agent) const {
  for (const AgentRun& a : agents_)
    if (scenario_.agents[a.agent].name == agent) return a.status;
  throw std::out_of_range("no agent '" + std::string(agent) + "'");
}

}  // namespace midas::exec
