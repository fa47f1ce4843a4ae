#include "server/live_mission.hpp"

#include "server/views.hpp"

namespace midas::server {

using nlohmann::json;

std::string_view phase_name(Phase p) {
  switch (p) {
    case Phase::Idle: return "idle";
    case Phase::Planning: return "planning";
    case Phase::Running: return "running";
    case Phase::Finished: return "finished";
  }
  return "idle";
}

LiveMission::LiveMission(const world::World& world)
    : model_(world), routes_(std::make_unique<world::RoutePlanner>(world)) {}

int LiveMission::begin(const std::string& goal, int request) {
  std::lock_guard lock(mutex_);
  ++mission_;
  phase_ = Phase::Planning;
  goal_ = goal;
  request_ = request;
  merged_ = json::array();
  plan_ = nullptr;
  plans_ = json::array();
  told_.clear();
  scenario_ = nullptr;
  steps_ = {};
  steps_entered_ = json::array();
  current_state_.clear();
  current_step_ = nullptr;
  doing_ = "Planning.";  // the request in the person's words comes with accepted()
  time_s_ = 0;
  states_entered_ = json::array();
  messages_ = json::array();
  trace_ = json::array();
  report_ = nullptr;
  error_ = nullptr;
  events_.clear();  // a stream that lags behind gets the new mission from its start
  push_event_locked("mission", {{"mission", mission_}, {"goal", goal}, {"request", request}});
  trace_line_locked(0, "mission", "goal: " + goal);
  return mission_;
}

void LiveMission::fail(const std::string& reason, const json& diagnostics) {
  std::lock_guard lock(mutex_);
  phase_ = Phase::Finished;
  error_ = {{"reason", reason}, {"diagnostics", diagnostics}};
  doing_ = "Not started: " + reason;
  trace_line_locked(time_s_, "error", reason);
  push_event_locked("error", error_);
  changed_.notify_all();
}

void LiveMission::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

void LiveMission::accepted(std::string_view said) {
  std::lock_guard lock(mutex_);
  if (!said.empty() && phase_ == Phase::Planning) doing_ = "Planning: " + std::string(said) + ".";
}

void LiveMission::replanned(std::string_view reason, int attempt, const supervisor::MissionPlan& plan) {
  {
    std::lock_guard lock(mutex_);
    replanning_ = {{"attempt", attempt}, {"reason", reason}, {"told", plan.told}};
    told_ = plan.told;
  }
  planned(plan);
}

void LiveMission::planned(const supervisor::MissionPlan& plan) {
  json p = plan_json(plan, model_, routes_.get());
  json s = scenario_json(plan.scenario);
  std::lock_guard lock(mutex_);
  json entry = replanning_.is_null() ? json{{"attempt", 0}, {"reason", ""}, {"told", ""}} : replanning_;
  replanning_ = nullptr;
  entry["time_s"] = time_s_;
  entry["plan"] = p;
  plans_.push_back(std::move(entry));
  plan_ = std::move(p);
  scenario_ = std::move(s);
  steps_ = plan.steps;
  said_.clear();
  for (const auto& s : plan.said) said_.push_back(s.person);
  steps_entered_ = json::array();  // of this plan: a replan starts its table afresh
  phase_ = Phase::Running;
  // A replan says why, rather than the failed plan's last words ("The task failed").
  doing_ = plan.told.empty() ? "Starting." : plan.told;
  trace_line_locked(time_s_, "plan",
                    std::to_string(plan.plan.steps.size()) + " steps, cost " + std::to_string(plan.cost) + " for " +
                        plan.goal_pddl);
  push_event_locked("plan", {{"plan", plan_}, {"scenario", scenario_}, {"told", plan.told}, {"plans", plans_.size()}});
  changed_.notify_all();
}

void LiveMission::state_entered(std::string_view state, std::string_view note, supervisor::Duration time) {
  std::lock_guard lock(mutex_);
  time_s_ = seconds(time);
  current_state_ = state;
  std::optional<std::size_t> step = steps_.step_of(state);
  // In the person's words when the package has them for this step, else the state's note.
  std::string says = step && *step < said_.size() ? said_[*step] : "";
  doing_ = !says.empty() ? says : note.empty() ? std::string(state) : std::string(note);
  current_step_ = step ? json(*step) : json(nullptr);
  // A step's later stages are the same step: listed once.
  if (step && (steps_entered_.empty() || steps_entered_.back() != *step)) steps_entered_.push_back(*step);
  json e = {{"state", state}, {"step", current_step_}, {"note", note}, {"says", says}, {"time_s", time_s_}};
  states_entered_.push_back(e);
  trace_line_locked(time_s_, "state", std::string(state));
  push_event_locked("state", std::move(e));
}

void LiveMission::message(std::string_view kind, std::string_view text, supervisor::Duration time) {
  std::lock_guard lock(mutex_);
  time_s_ = seconds(time);
  json e = {{"kind", kind}, {"text", text}, {"time_s", time_s_}};
  if (kind == "display") messages_.push_back(e);
  trace_line_locked(time_s_, std::string(kind), std::string(text));
  push_event_locked("message", std::move(e));
}

void LiveMission::world_snapshot(const WorldSnapshot& world, supervisor::Duration time) {
  json w = snapshot_json(world, seconds(time));
  std::lock_guard lock(mutex_);
  world_ = std::move(w);
  ++world_version_;
  changed_.notify_all();
}

void LiveMission::finished(const supervisor::MissionReport& report) {
  json r = report_json(report);
  std::lock_guard lock(mutex_);
  phase_ = Phase::Finished;
  report_ = r;
  if (!report.final_state.empty()) current_state_ = report.final_state;
  // The person reads the outcome; the cause, in the engineer's words, is in the report and trace.
  doing_ = r["outcome_text"].get<std::string>();
  trace_line_locked(seconds(report.simulated), "finished", outcome_key(report.outcome) +
                                                             (report.cause.empty() ? "" : ": " + report.cause));
  push_event_locked("finished", {{"report", std::move(r)}});
}

void LiveMission::next_request(const supervisor::QueuedRequest& request) { begin(request.request, request.id); }

void LiveMission::merged(const supervisor::QueuedRequest& request, std::string_view goal_pddl, std::string_view why) {
  std::lock_guard lock(mutex_);
  goal_ += " and " + request.request;
  json m = {{"id", request.id}, {"goal", request.request}, {"said", request.said}, {"goal_pddl", goal_pddl}, {"why", why}};
  merged_.push_back(m);
  trace_line_locked(time_s_, "merged", "request " + std::to_string(request.id) + " (" + request.request +
                                           ") on the same trip: " + std::string(why));
  push_event_locked("merged", std::move(m));
}

void LiveMission::preempted(const supervisor::QueuedRequest& urgent) {
  std::lock_guard lock(mutex_);
  trace_line_locked(time_s_, "preempted", "urgent request " + std::to_string(urgent.id) + " (" + urgent.request +
                                              "): this one is set aside");
}

void LiveMission::queue_capacity(std::size_t capacity) {
  std::lock_guard lock(mutex_);
  queue_["capacity"] = capacity;
}

void LiveMission::queue_changed(const std::vector<supervisor::QueuedRequest>& waiting, bool held) {
  json requests = json::array();
  for (std::size_t i = 0; i < waiting.size(); ++i) {
    const supervisor::QueuedRequest& r = waiting[i];
    requests.push_back({{"id", r.id}, {"goal", r.request}, {"said", r.said}, {"urgent", r.urgent}, {"position", i + 1}});
  }
  std::lock_guard lock(mutex_);
  if (queue_["held"] == held && queue_["requests"] == requests) return;  // no change (the first look)
  queue_["held"] = held;
  queue_["requests"] = std::move(requests);
  push_event_locked("queue", queue_);
}

json LiveMission::queue() const {
  std::lock_guard lock(mutex_);
  return queue_;
}

int LiveMission::request_id() const {
  std::lock_guard lock(mutex_);
  return request_;
}

Phase LiveMission::phase() const {
  std::lock_guard lock(mutex_);
  return phase_;
}

int LiveMission::mission_number() const {
  std::lock_guard lock(mutex_);
  return mission_;
}

Phase LiveMission::wait_while_planning(std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [&] { return phase_ != Phase::Planning || closed_; });
  return phase_;
}

json LiveMission::status() const {
  std::lock_guard lock(mutex_);
  return {{"phase", phase_name(phase_)},
          {"mission", mission_},
          {"goal", goal_},
          {"request", request_},
          {"merged", merged_},
          {"queue", queue_},
          {"goal_pddl", plan_.is_null() ? json("") : plan_["goal_pddl"]},
          {"has_plan", !plan_.is_null()},
          {"plans", plans_.size()},
          {"told", told_},
          {"state", current_state_},
          {"step", current_step_},
          {"steps_entered", steps_entered_},
          {"doing", doing_},
          {"time_s", time_s_},
          {"states_entered", states_entered_},
          {"messages", messages_},
          {"report", report_},
          {"error", error_},
          {"event_id", next_event_id_ - 1}};
}

json LiveMission::plan() const {
  std::lock_guard lock(mutex_);
  return plan_;
}

json LiveMission::plans() const {
  std::lock_guard lock(mutex_);
  return {{"mission", mission_}, {"plans", plans_}};
}

json LiveMission::scenario() const {
  std::lock_guard lock(mutex_);
  return scenario_;
}

json LiveMission::trace() const {
  std::lock_guard lock(mutex_);
  return {{"mission", mission_}, {"lines", trace_}};
}

json LiveMission::live_world() const {
  std::lock_guard lock(mutex_);
  return world_;
}

std::uint64_t LiveMission::last_event_id() const {
  std::lock_guard lock(mutex_);
  return next_event_id_ - 1;
}

PendingUpdates LiveMission::updates_after(std::uint64_t after, std::uint64_t world_version,
                                          std::chrono::milliseconds wait) const {
  std::unique_lock lock(mutex_);
  auto pending = [&] {
    return closed_ || world_version_ > world_version || (!events_.empty() && events_.back().id > after);
  };
  changed_.wait_for(lock, wait, pending);
  PendingUpdates out;
  out.closed = closed_;
  for (const auto& e : events_) {
    if (e.id > after) out.events.push_back(e);
  }
  if (world_version_ > world_version) {
    out.world_changed = true;
    out.world = world_;
  }
  out.world_version = world_version_;
  return out;
}

void LiveMission::push_event_locked(std::string type, json data) {
  events_.push_back({next_event_id_++, std::move(type), std::move(data)});
  changed_.notify_all();
}

void LiveMission::trace_line_locked(double time_s, std::string kind, std::string text) {
  trace_.push_back({{"time_s", time_s}, {"kind", std::move(kind)}, {"text", std::move(text)}});
}

}  // namespace midas::server
