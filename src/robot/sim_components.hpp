#pragma once
// The generic simulated components: a base on a map, an arm with named poses, a gripper with an
// optical barrier, a camera, a display, a door actuator, an appliance, a tray, and the passive
// ones (the home's door sensors, the person). Each is configured by its SimSpec (from the robot
// description: its name, which behaviour each verb is, which field carries what, the events it
// answers with), acts on the ground truth (SimWorld) and answers through its event sink;
// docs/robot.md describes the behaviours, timings and events. Every answer is sent from
// advance(), never from command(), so that a command's result always reaches the executor at a
// later tick, as a real one would.
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "robot/component.hpp"
#include "robot/sim_spec.hpp"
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
  double person_s = 3.0;                  // the person takes an item from the tray or puts one on it
  double appliance_ready_s = 120.0;       // an appliance ready after switching on (unless its setting says)
};

// The route planner as the base sees it (world::RoutePlanner::route, or a test double).
using RouteFn = std::function<std::optional<world::Route>(world::Point2 from, world::Point2 to,
                                                          const std::set<std::string>& closed_doors)>;
// Moving closer to a point, as world::RoutePlanner::approach.
using ApproachFn = std::function<world::Approach(world::Point2 from, world::Point2 target, double within,
                                                 const std::set<std::string>& closed_doors)>;

// Mobile base (kind `base`). Behaviours: drive_to(target=WAYPOINT, heading=ANGLE) -> success
// (target, distance_m) | failure(reason, target[, door]); approach_item(object=ITEM) -> success(object,
// distance_m) | failure(reason, object[, door]): drives the shortest way until the item lies within
// the arm's reach (less SimTimings::approach_margin_m), 0 m when it already does, still working
// from the waypoint it stood at; halt (no event; a move in progress ends without an answer).
// Bumper changes (fault `bumper`) are sent as its bumper_pressed / bumper_released events.
class SimBase : public Component {
 public:
  // Without `approaches`, approach commands fail (a base with no planner for them).
  SimBase(SimSpec spec, SimWorld& world, RouteFn routes, const SimTimings& timings, EventSink sink,
          ApproachFn approaches = {});
  bool busy() const override { return move_.has_value(); }
  Duration next_change(Duration now) const override;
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
    const SimCommand* command = nullptr;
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

  SimSpec spec_;
  SimWorld& world_;
  RouteFn routes_;
  ApproachFn approaches_;
  const SimTimings& timings_;
  std::optional<Move> move_;
  bool bumper_ = false;
  bool bumper_sent_ = false;
};

// Arm with named poses (kind `arm`). Behaviours: move_to_pose(position=POINT3D,
// rotation=ROTATION3D) -> success(position, rotation), reach_until_barrier(object=ITEM,
// stroke_mm=INT) -> success(object), push_door(door=DOOR) -> success(door); each |
// failure(reason); halt (no event). push_door: it takes the door's opening time and needs the
// base within the door's handle reach of its centre and a door the arm can open; the door is
// then open.
class SimArm : public Component {
 public:
  SimArm(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return motion_.has_value(); }
  Duration next_change(Duration now) const override;
  // Fault arm-fails: the next move or barrier move fails (gripper commands do not count).
  void fail_next(std::string reason) { fail_next_ = std::move(reason); }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Motion {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    bool barrier = false;
    std::string position, rotation;  // move: the target pose
    std::string object;              // barrier: the item expected between the jaws
    std::string door;                // push_door: the door whose handle it pushes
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

  SimSpec spec_;
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Motion> motion_;
  std::optional<std::string> fail_next_;
};

// Gripper with an optical barrier (kind `gripper`). Behaviours: release, grip (grips what is between
// the jaws, if anything), grip_object (fails with nothing between the jaws) -> success(jaws)
// | failure(reason). Opening with an item puts it where the arm points: into the person's hand
// (the pose whose role is person_takes, at the person's waypoint; also its `taken` event (object)),
// into a scene (its approach pose at its waypoint); at any other pose it lands at the base's waypoint.
class SimGripper : public Component {
 public:
  SimGripper(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return action_.has_value(); }
  Duration next_change(Duration now) const override;

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Action {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    bool open = false;
    bool on_object = false;
    std::optional<std::string> fail;
    bool started = false;
    Duration start{0};
  };
  void finish(Action& a);

  SimSpec spec_;
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Action> action_;
};

// Camera (kind `camera`). Behaviour: look_for(scene=SCENE, object=ITEM) -> success(object, scene)
// | failure(reason, object): found when the item lies in that scene and the base stands at the
// scene's waypoint.
class SimCamera : public Component {
 public:
  SimCamera(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return look_.has_value(); }
  Duration next_change(Duration now) const override;

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Look {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    std::string scene, object;
    std::optional<std::string> fail;
    bool started = false;
    Duration start{0};
  };
  SimSpec spec_;
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Look> look_;
};

// The person's screen (kind `display`). Behaviour: show_line(text=STRING, type=WORD); no events. Keeps
// every line in order, for the run's report and the web page.
class SimDisplay : public Component {
 public:
  struct Line {
    Duration at{0};
    std::string type;  // LOW, NORMAL, HIGH, STATUS, ...
    std::string text;
  };
  SimDisplay(SimSpec spec, EventSink sink) : Component(spec.name, std::move(sink)), spec_(std::move(spec)) {}
  bool busy() const override { return false; }
  const std::vector<Line>& lines() const { return lines_; }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override { now_ = now; }

 private:
  SimSpec spec_;
  Duration now_{0};
  std::vector<Line> lines_;
};

// The actuator of a motor-driven door of the home (kind `door`). Behaviours: swing_open(door=DOOR),
// swing_shut(door=DOOR) -> success(door) | failure(reason, door): takes the door's opening time (1 s
// when it is already so); a door stuck (fault door-stuck) does not move and fails at the end of
// that time. The robot then believes the door as it is.
class SimDoorActuator : public Component {
 public:
  SimDoorActuator(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return job_.has_value(); }
  Duration next_change(Duration now) const override;

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Job {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    std::string door;
    bool open = true;
    std::optional<std::string> fail;
    bool started = false;
    Duration start{0}, duration{0};
  };
  SimSpec spec_;
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Job> job_;
};

// An appliance of the home switched on by the robot (kind `appliance`: a kettle, an oven), named
// after its component. Behaviours: switch_on, switch_off -> success(appliance) | failure(reason);
// await_ready -> success(appliance) when it is ready (at once if it is), failure(reason) when it
// is off. Ready `ready_after_s` (setting) after switching on; it then also sends its `ready` event.
class SimAppliance : public Component {
 public:
  SimAppliance(SimSpec spec, const SimTimings& timings, EventSink sink);
  bool busy() const override { return !pending_.empty(); }
  Duration next_change(Duration now) const override;
  bool on() const { return on_; }
  bool ready() const { return ready_; }

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Pending {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    std::string behaviour;
  };
  SimSpec spec_;
  double ready_after_s_;
  bool on_ = false, ready_ = false;
  Duration on_since_{0};
  Duration now_{0};
  std::vector<Pending> pending_;  // answered at the next advance; await_ready when ready
};

// A tray the person loads and unloads (kind `tray`): it carries one item, as the gripper holds
// one. Behaviours: load(object=ITEM): asks the person to put the item on the tray (the base at
// the person's waypoint, the item with the person or lying there); offer(object=ITEM): asks the
// person to take it (the base at the person's waypoint; also its `taken` event);
// present(object=ITEM, scene=SCENE): shows the item on the tray at a scene (the base at the
// scene's waypoint). Each -> success(object) | failure(reason, object), after the person's time
// (person_s; present at once).
class SimTray : public Component {
 public:
  SimTray(SimSpec spec, SimWorld& world, const SimTimings& timings, EventSink sink);
  bool busy() const override { return job_.has_value(); }
  Duration next_change(Duration now) const override;

 protected:
  void on_command(const Command& c) override;
  void on_advance(Duration now) override;

 private:
  struct Job {
    std::uint64_t request = 0;
    const SimCommand* command = nullptr;
    std::string behaviour, object, scene;
    bool started = false;
    Duration start{0};
  };
  std::optional<std::string> refusal(const Job& j) const;
  SimSpec spec_;
  SimWorld& world_;
  const SimTimings& timings_;
  std::optional<Job> job_;
};

// A component that takes no command and sends only what the robot sends for it (kinds `home`:
// the door sensors, and `person`: the emergency stop).
class SimPassive : public Component {
 public:
  SimPassive(SimSpec spec, EventSink sink) : Component(spec.name, std::move(sink)), spec_(std::move(spec)) {}
  bool busy() const override { return false; }
  const SimSpec& spec() const { return spec_; }

 protected:
  void on_command(const Command& c) override { spec_.command(c); }  // refuses every verb
  void on_advance(Duration) override {}

 private:
  SimSpec spec_;
};

// What the simulated components need beside their spec.
struct SimEnvironment {
  RouteFn routes;
  ApproachFn approaches;
  const SimTimings* timings = nullptr;
};
// The simulated component of the spec's kind; InputError-free: the kind is checked before
// (check_simulation), an unknown one gives a passive component.
std::unique_ptr<Component> make_sim_component(const SimSpec& spec, SimWorld& world, const SimEnvironment& env,
                                              EventSink sink);

}  // namespace midas::robot
