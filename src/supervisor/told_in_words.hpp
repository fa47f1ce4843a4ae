#pragma once
// What the person is told, in the package's words (issue 19.1, 19.4): an observer that passes
// everything on to another, with the display's messages said in the person's words
// (package::PersonText) and, after each replan, why and what the robot does now ("The kitchen
// door is closed; I am going through the hall door to the entrance hall") as a display message
// and as MissionPlan::told. Mission::run puts it before the caller's observer.
#include <string>
#include <string_view>

#include "package/person_text.hpp"
#include "supervisor/mission.hpp"

namespace midas::supervisor {

// The sentence for a replan: `reason` (the supervisor's, with PDDL names) in the person's
// words, then the first thing the new plan does that the one before did not (its person
// sentence), or "I am trying again" when nothing is new.
std::string replan_told(const package::PersonText& person, std::string_view reason, const MissionPlan* before,
                        const MissionPlan& after);

class ToldInWords : public MissionObserver {
 public:
  ToldInWords(MissionObserver& next, const package::PersonText& person) : next_(next), person_(person) {}

  void planned(const MissionPlan& plan) override;
  void replanned(std::string_view reason, int attempt, const MissionPlan& plan) override;
  void replan_failed(std::string_view reason, int attempt, std::string_view why, std::string_view door) override {
    next_.replan_failed(reason, attempt, why, door);
  }
  void state_entered(std::string_view state, std::string_view note, Duration time) override {
    now_ = time;
    next_.state_entered(state, note, time);
  }
  void message(std::string_view kind, std::string_view text, Duration time) override;
  void world_changed(const robot::RobotState& robot, Duration time) override {
    now_ = time;
    next_.world_changed(robot, time);
  }
  void finished(const MissionReport& report) override;
  void accepted(std::string_view said) override { next_.accepted(said); }
  // A new request of the run: its first plan is not a replan of the last one's.
  void next_request(const QueuedRequest& request) override {
    planned_ = false;
    next_.next_request(request);
  }
  void merged(const QueuedRequest& request, std::string_view goal_pddl, std::string_view why) override {
    next_.merged(request, goal_pddl, why);
  }
  void preempted(const QueuedRequest& urgent) override { next_.preempted(urgent); }

 private:
  // The plan with a person's sentence for each step the package's words leave out: its
  // state's note in the person's words.
  MissionPlan worded(const MissionPlan& plan) const;

  MissionObserver& next_;
  const package::PersonText& person_;
  MissionPlan last_;  // the plan told last (for the next replan's "what is new")
  bool planned_ = false;
  Duration now_{0};
};

}  // namespace midas::supervisor
