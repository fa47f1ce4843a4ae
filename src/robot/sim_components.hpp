#pragma once
// The simulated SAM components: mobile base, MANUS arm, gripper, camera, display. Each acts on
// the ground truth (SimWorld) and answers through its event sink; docs/robot.md describes their
// verbs, timings and events. Every answer is sent from advance(), never from command(), so that
// a command's result always reaches the executor at a later tick, as a real one would.
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robot/component.hpp"
#include "robot/sim_world.hpp"
#include "world/route.hpp"

namespace midas::robot {

// How long the simulated actions take, beyond what the world gives (robot.speed_m_s for the base,
// robot.arm_speed_m_s for the arm).
struct SimTimings {
  double min_arm_move_s = 1.0;            // the shortest Cartesian move of the arm
  double gripper_s = 1.0;                 // opening or closing the gripper
  double camera_recognition_s = 2.0;      // one recognition in the arm cameras' image
  double barrier_object_distance_m = 0.05;  // from an item's approach pose to the item between the jaws
  double door_check_step_m = 0.05;        // spacing of the points of a route checked against a closed door
  double approach_margin_m = 0.05;        // an approach stops this much inside the arm's reach
};

// The route planner as the base sees it (world::RoutePlanner::route, or a test double).
using RouteFn = std::function<std::optional<world::Route>(world::Point2 from, world::Point2 to,
                                                          const std::set<std::string>& closed_doors)>;
// Moving closer to a point, as world::RoutePlanner::approach.
using ApproachFn = std::function<world::Approach(world::Point2 from, world::Point2 target, double within,
                                                 const std::set<std::string>& closed_doors)>;

// Mobile base. Verbs: move_to(target=WAYPOINT, heading=ANGLE) -> Base_MoveFulfilled |
// Base_MoveFailed(reason); approach(object=ITEM) -> Base_ApproachFulfilled(object, distance_m) |
// Base_ApproachFailed(object, reason): drives the shortest way until the item lies within the
// arm's reach (less SimTimings::approach_margin_m), 0 m when it already does, still working from
// the waypoint it stood at; stop() (no event; a move in progress ends without an answer).
// Bumper changes (fault `bumper`) are sent as Base_BumperPressed / Base_BumperReleased.
class SimBase : public Component {
 public:
  // Without `approaches`, approach commands fail (a base with no planner for them).
  SimBase(SimWorld& world, RouteFn routes, const SimTimings& timings, EventSink sink, ApproachFn approaches = {});
  bool busy() const override { return move_.has_value(); }
  // The route being followed (nullptr when standing).
  const world::Route* route() const { return move_ ? &move_->route : nullptr; }
  void set_bumper(bool pressed);
  bool bumper() const { return bumper_; }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Move {
    std::uint64_t request = 0;
    std::string target;
    std::string heading;
    std::string object;       // an approach of this item (target and heading empty)
    std::string works_from;   // an approach: the waypoint the base still works from
    std::optional<std::string> fail;  // fails at the next advance, for this reason
    bool started = false;
    Duration start{0};
    world::Route route;
    std::vector<double> along;  // distance from the start to each route point
    double travelled = 0;
    double limit = 0;           // where it will stop: the route's end, or before a closed door
    std::string blocked_by;     // the closed door that set `limit`, if any
    std::uint64_t doors_seen = 0;
  };
  void begin(Move& m, Duration now);
  void begin_approach(Move& m);
  void follow(Move& m, world::Route route);
  void check_doors(Move& m);
  Event failed(const Move& m, std::string reason) const;
  world::Point2 point_at(const Move& m, double distance, double* heading) const;

  SimWorld& world_;
  RouteFn routes_;
  ApproachFn approaches_;
  const SimTimings& timings_;
  std::optional<Move> move_;
  bool bumper_ = false;
  bool bumper_sent_ = false;
};

// MANUS arm. Verbs: move(position=POINT3D, rotation=ROTATION3D), move_until_barrier(object=ITEM,
// max_distance_mm=INT), open_door(door=DOOR) -> Manus_ArmCommandFulfilled |
// Manus_OpticalBarrierCrossed | Manus_ArmCommandFailed(reason); stop() (no event). open_door
// pushes the door's handle: it takes the door's opening time and needs the base within the
// door's handle reach of its centre and a door the arm can open; the door is then open.
class SimArm : public Component {
 public:
  SimArm(SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return motion_.has_value(); }
  // Fault arm-fails: the next move or barrier move fails (gripper commands do not count).
  void fail_next(std::string reason) { fail_next_ = std::move(reason); }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Motion {
    std::uint64_t request = 0;
    bool barrier = false;
    std::string position, rotation;  // move: the target pose
    std::string object;              // barrier: the item expected between the jaws
    std::string door;                // open_door: the door whose handle it pushes
    double max_distance_m = 0;
    bool started = false;
    Duration start{0};
    Duration duration{0};
    world::Point3 from, to;
    std::optional<std::string> fail;  // the outcome: failure with this reason, else success
  };
  void begin(Motion& m, Duration now);
  std::optional<std::string> unreachable(const std::string& position, const std::string& rotation) const;
  std::optional<std::string> barrier_miss(const std::string& object) const;

  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Motion> motion_;
  std::optional<std::string> fail_next_;
};

// Gripper (part of the MANUS: it answers with the arm's events). Verbs: open(action=SOPEN_GRIPPER_FULL),
// close(action=SCLOSE_GRIPPER_FULL | SCLOSE_GRIPPER_ON_OBJECT) -> Manus_ArmCommandFulfilled |
// Manus_ArmCommandFailed(reason). Opening with an item puts it where the arm points: down at the
// waypoint (drop pose), into the person's hand (hand-over pose at the person's waypoint; also
// User_ObjectTaken(object)), into a scene (its approach pose at its waypoint); elsewhere it falls
// at the base's waypoint.
class SimGripper : public Component {
 public:
  SimGripper(SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return action_.has_value(); }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Action {
    std::uint64_t request = 0;
    bool open = false;
    bool on_object = false;
    std::optional<std::string> fail;
    bool started = false;
    Duration start{0};
  };
  void finish(Action& a);

  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Action> action_;
};

// Arm cameras. Verb: recognize(scene=SCENE, object=ITEM) -> Camera_ObjectRecognized |
// Camera_ObjectNotFound(reason): found when the item lies in that scene and the base stands at
// the scene's waypoint.
class SimCamera : public Component {
 public:
  SimCamera(SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return look_.has_value(); }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Look {
    std::uint64_t request = 0;
    std::string scene, object;
    std::optional<std::string> fail;
    bool started = false;
    Duration start{0};
  };
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Look> look_;
};

// The person's screen. Verb: show(text=STRING, type=WORD); no events. Keeps every line in order,
// for the run's report and (later) the web page.
class SimDisplay : public Component {
 public:
  struct Line {
    Duration at{0};
    std::string type;  // LOW, NORMAL, HIGH, STATUS, ...
    std::string text;
  };
  explicit SimDisplay(EventSink sink) : Component("display", std::move(sink)) {}
  bool busy() const override { return false; }
  const std::vector<Line>& lines() const { return lines_; }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override { now_ = now; }

 private:
  Duration now_{0};
  std::vector<Line> lines_;
};

}  // namespace midas::robot
