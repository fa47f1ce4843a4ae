#pragma once
// What the page needs of the current mission, kept under one mutex: the mission's thread writes
// it (as the mission's observer), HTTP threads read it. Everything is stored as JSON when it
// happens, so that a reader only copies. Discrete happenings (plan, states, messages, the end)
// go into an event log with increasing ids for the SSE stream; the world is only its latest
// snapshot with a version number, as the page needs no history of it.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/world_snapshot.hpp"
#include "supervisor/mission.hpp"
#include "world/route.hpp"
#include "world/world_model.hpp"

namespace midas::server {

enum class Phase { Idle, Planning, Running, Finished };
std::string_view phase_name(Phase p);  // "idle", "planning", "running", "finished"

struct LiveEvent {
  std::uint64_t id = 0;
  std::string type;  // "mission", "plan", "state", "message", "finished", "error"
  nlohmann::json data;
};

// What an SSE stream has not sent yet.
struct PendingUpdates {
  std::vector<LiveEvent> events;
  bool world_changed = false;
  nlohmann::json world;  // when world_changed
  std::uint64_t world_version = 0;
  bool closed = false;   // the server is shutting down
};

class LiveMission : public supervisor::MissionObserver, public supervisor::QueueObserver {
 public:
  explicit LiveMission(const world::World& world);

  // --- Written by the server around a run.
  // A new mission starts: forgets the previous one. Returns its number (1, 2, ...). `request`:
  // its id among the requests (supervisor::RequestQueue), 0 for none.
  int begin(const std::string& goal, int request = 0);
  // The goal was refused (InputError) or the run threw: the mission ends with this reason.
  void fail(const std::string& reason, const nlohmann::json& diagnostics);
  // Wakes every waiting stream for good (server shutdown).
  void close();

  // --- MissionObserver: the mission's thread.
  void accepted(std::string_view said) override;
  void planned(const supervisor::MissionPlan& plan) override;
  // The plan running so far goes into the mission's history, with why it was left.
  void replanned(std::string_view reason, int attempt, const supervisor::MissionPlan& plan) override;
  void state_entered(std::string_view state, std::string_view note, supervisor::Duration time) override;
  void message(std::string_view kind, std::string_view text, supervisor::Duration time) override;
  void world_changed(const robot::RobotState& state, supervisor::Duration time) override;
  void finished(const supervisor::MissionReport& report) override;
  // The run goes on with a queued request: a new mission, as begin().
  void next_request(const supervisor::QueuedRequest& request) override;
  void merged(const supervisor::QueuedRequest& request, std::string_view goal_pddl, std::string_view why) override;
  void preempted(const supervisor::QueuedRequest& urgent) override;
  // --- QueueObserver: any thread. The waiting requests, in status() and as a "queue" event.
  void queue_changed(const std::vector<supervisor::QueuedRequest>& waiting, bool held) override;
  void queue_capacity(std::size_t capacity);
  // What world_changed records; a test double calls it directly.
  void world_snapshot(const WorldSnapshot& world, supervisor::Duration time);

  // --- Read by HTTP handlers.
  Phase phase() const;
  int mission_number() const;
  // Blocks until the mission has left Phase::Planning or `timeout` passed; returns the phase.
  Phase wait_while_planning(std::chrono::milliseconds timeout) const;
  nlohmann::json status() const;
  nlohmann::json plan() const;      // null before a plan
  nlohmann::json scenario() const;  // null before a plan
  nlohmann::json trace() const;     // {"lines": [...]}
  // Every plan of the mission, the first first: {"mission", "plans": [{"attempt", "reason",
  // "told", "plan"}]}; the last is the current one (docs/web.md).
  nlohmann::json plans() const;
  nlohmann::json live_world() const;  // null before the first snapshot
  // {"held", "capacity", "requests": [{"id", "goal", "said", "urgent", "position"}]} (docs/web.md)
  nlohmann::json queue() const;
  int request_id() const;  // of the current mission; 0 for none
  std::uint64_t last_event_id() const;

  // Events with id > after and the world if newer than `world_version`, waiting up to `wait`
  // for something to send.
  PendingUpdates updates_after(std::uint64_t after, std::uint64_t world_version,
                               std::chrono::milliseconds wait) const;

 private:
  void push_event_locked(std::string type, nlohmann::json data);
  void trace_line_locked(double time_s, std::string kind, std::string text);

  const world::World& model_;  // names and places, for the plan's route
  std::unique_ptr<world::RoutePlanner> routes_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool closed_ = false;
  Phase phase_ = Phase::Idle;
  int mission_ = 0;
  std::string goal_;
  int request_ = 0;
  nlohmann::json merged_ = nlohmann::json::array();  // requests folded into this one
  nlohmann::json queue_ = {{"held", false}, {"capacity", 0}, {"requests", nlohmann::json::array()}};
  nlohmann::json plan_;
  nlohmann::json plans_ = nlohmann::json::array();  // of this mission, the current one last
  nlohmann::json replanning_;  // the replan whose plan planned() is about to record
  std::string told_;  // the last replan told to the person ("The kitchen door is closed; ...")
  translate::StepMap steps_;  // of the plan running: the step of each state entered
  std::vector<std::string> said_;  // of that plan: each step in the person's words ("" for none)
  nlohmann::json scenario_;
  std::string current_state_;
  nlohmann::json current_step_;   // the plan step of current_state_, or null
  nlohmann::json steps_entered_ = nlohmann::json::array();  // the steps of the current plan entered so far
  std::string doing_;  // what the robot is doing, in words
  double time_s_ = 0;
  nlohmann::json states_entered_ = nlohmann::json::array();
  nlohmann::json messages_ = nlohmann::json::array();  // what the display showed
  nlohmann::json trace_ = nlohmann::json::array();
  nlohmann::json report_;
  nlohmann::json error_;
  nlohmann::json world_;
  std::uint64_t world_version_ = 0;
  std::vector<LiveEvent> events_;  // of the current mission
  std::uint64_t next_event_id_ = 1;
};

}  // namespace midas::server
