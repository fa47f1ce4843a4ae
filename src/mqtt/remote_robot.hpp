#pragma once
// The executor's side of components served over MQTT: a CommandPort whose commands go through
// the broker to `midas component` processes, and whose advance() is one step of the shared
// simulated clock (docs/mqtt.md). Used as SimRobot is:
//
//   midas::mqtt::RemoteRobot robot(world, {.broker = parse_broker_url("mqtt://127.0.0.1:1883")});
//   robot.start();                                        // waits for every component to be online
//   midas::robot::register_command_handlers(handlers, description, robot, objects);
//   midas::robot::RunObserver observer(robot);
//   midas::exec::Executor executor(compiled, {.observers = {&observer, &progress}});
//   robot.connect(executor);
//   while (executor.step()) robot.advance(executor.now());
//   robot.state().held;                                   // the robot as its components reported it
//
// Determinism: each advance publishes a clock tick and waits until every live component has
// answered it with the events and world changes of that tick; the events are then posted in the
// robot description's component order, as SimRobot::advance does, so the executor sees the same
// events at the same ticks as in process.
//
// Ownership: start() claims every component for this run (a component refuses while another
// active run owns it: start() then throws, naming it), and publishes the run as active on
// <prefix>/executor until the robot is destroyed (its last will says so if the process dies).
// Only what the claimed copy of a component sends is taken: a reply for the request awaited from
// that component, an answer to the tick awaited, events naming a request that component is
// carrying out; anything else is dropped, counted and logged (RemoteOptions::log).
//
// Failures: a component that goes offline (its last will, while this side's connection stays up
// for offline_grace_s: not a broker shutting down) or does not answer a command or a tick
// within answer_timeout_s is dead for the rest of the run; the command it was carrying out (or the
// next one sent to it) ends with the command's failure answer of the robot description (the
// first of its `answers` marked `failure`) and a reason. A broker that goes away is waited
// for: commands and ticks are sent again once it is back (the components answer repeats from
// memory); after reconnect_timeout_s without it (at once if the broker then refuses the login or
// the TLS handshake) the run is stopped (Executor::request_stop) and nothing more is sent.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "exec/executor.hpp"
#include "mqtt/broker.hpp"
#include "mqtt/protocol.hpp"
#include "robot/command_port.hpp"
#include "robot/robot_link.hpp"
#include "robot/robot_state.hpp"

namespace midas::mqtt {

class Client;

struct RemoteOptions {
  BrokerOptions broker;
  std::string prefix = "midas";
  // The robot description the components follow: their commands' answers (which one is the
  // failure that ends a command of a dead component), the bumper's events. Required.
  robot::RobotDescription robot;
  // The components served over the broker, in the description's order; empty: every component of
  // the description that takes commands.
  std::vector<std::string> components;
  double answer_timeout_s = 5;      // wall clock, while the broker is reachable
  double reconnect_timeout_s = 30;  // wall clock without the broker before the run stops
  double start_timeout_s = 10;      // for start(): the broker and every component online
  double resend_s = 0.5;            // an unanswered command or tick is sent again this often
  // A component's "offline" (its last will) counts once this side's own connection has stayed up
  // this long after it: a broker that shuts down (SIGTERM) publishes every client's will first.
  double offline_grace_s = 1;
  // Ticks only the components with a command in progress, and skips the ticks during which every
  // one of them has said it stays quiet (docs/mqtt.md, "Simulated time"). False: lock step, every
  // tick to every component (the executor's copy of the world then moves at every tick, for a
  // viewer; and bench_mqtt measures the round trips so).
  bool skip_idle = true;
  // Where dropped messages are told (malformed, too deep or too large, stale, forged): the first
  // ten, then every thousandth with the count so far. Null: counted only (RemoteStats::dropped).
  std::ostream* log = &std::cerr;
};

// A change of the home reported by a device (a door sensor), as the supervisor sees it.
struct HomeChange {
  robot::Duration at{0};
  std::string door;
  bool open = true;
};

struct RemoteStats {
  std::uint64_t ticks = 0;
  std::uint64_t commands = 0;
  std::uint64_t resent = 0;        // commands and ticks sent again (after a reconnect or a lost message)
  std::uint64_t reconnections = 0;  // connections to the broker after the first
  std::uint64_t dropped = 0;       // malformed or stale messages
  std::uint64_t skipped = 0;       // the executor's ticks not sent: no component awake, or every awake one quiet
  std::uint64_t catch_ups = 0;     // ticks sent before a command, for the ticks skipped until then
};

class RemoteRobot : public robot::CommandPort {
 public:
  // `world` must outlive the robot; the components must have loaded the same world.
  RemoteRobot(const world::World& world, RemoteOptions options);
  ~RemoteRobot() override;
  RemoteRobot(const RemoteRobot&) = delete;
  RemoteRobot& operator=(const RemoteRobot&) = delete;

  // Connects and waits until every component is online. Throws std::runtime_error naming what is
  // missing: the broker (and why it refused), or the components not online. A refused login or
  // a failed TLS handshake throws at once, without waiting for start_timeout_s.
  void start();

  // Every event from now on is also posted to the executor (by name); its stop is requested when
  // the broker is lost for good.
  void connect(exec::Executor& executor);
  void connect(robot::EventSink sink) override { forward_ = std::move(sink); }

  std::uint64_t send(robot::Command c) override;
  using CommandPort::send;
  // One tick of the shared clock, after the executor's step, with its time. True when the world
  // changed in this tick (for a viewer: redraw).
  bool advance(robot::Duration now) override;

  // Publishes the world's state, retained, on <prefix>/world (at the end of a run).
  void publish_world();

  bool bumper_pressed() const override { return bumper_pressed_; }
  const robot::RobotState& state() const override { return state_; }
  robot::Duration now() const override;
  const std::vector<robot::LoggedCommand>& commands() const override { return commands_; }
  const std::vector<robot::LoggedEvent>& events() const override { return events_; }
  const std::vector<robot::AppliedFault>& applied_faults() const override { return no_faults_; }
  const robot::RobotDescription* robot_description() const override { return &options_.robot; }

  // The broker could not be reached within reconnect_timeout_s: the run was asked to stop.
  bool link_lost() const { return lost_; }
  const std::string& link_error() const { return link_error_; }
  // Components dead in this run, with why: "base: went offline (its last will)".
  std::vector<std::string> dead_components() const;
  // The same, with the run's time at which each was found dead.
  std::vector<robot::DeadComponent> dead() const;
  const std::vector<HomeChange>& home_changes() const { return home_changes_; }
  RemoteStats stats() const;
  std::uint64_t run_id() const { return run_; }

 private:
  struct Peer {
    std::string name;
    bool dead = false;
    std::string why;
    robot::Duration died_at{0};
    bool awake = true;            // it has a command in progress: it gets the clock's ticks
    robot::Duration quiet{0};     // it said it will emit nothing before this time
    std::uint64_t outstanding = 0;  // the command it is carrying out (0: none)
    std::set<std::uint64_t> open;   // the commands sent to it that no event has answered yet
  };
  enum class Wait { Done, Timeout, LinkLost };
  template <class Done, class Resend>
  Wait wait(Done done, Resend resend);
  void on_message(const std::string& topic, const std::string& payload, bool retained);
  void drop(const std::string& why);  // under the lock
  Peer* peer(const std::string& name);
  bool offline(const std::string& component) const;  // under the lock
  void kill(Peer& p, const std::string& why);
  void fail(const Peer& p, std::uint64_t request, const std::string& reason);
  void deliver(const robot::Event& e);
  void lose_link();
  // Sends the tick at `t` to the awake components (with the ticks skipped before it) and takes
  // their answers; `home`: what the home's devices changed at `t`.
  void send_tick(robot::Duration t, const WorldState& home);
  void catch_up();  // the ticks skipped so far are sent now (before a command: as in process)
  void deliver_failures();
  void claim();          // in start(): every component for this run
  void release();        // the run has ended: another may claim the components
  bool answered(const robot::Command& c) const;  // the description gives it answers (not a stop, not a line shown)
  bool from_claimed(const std::string& component, const std::string& node, const std::string& topic);  // under the lock

  RemoteOptions options_;
  Topics topics_;
  robot::RobotState state_;  // the world file's start, then the components' reports
  std::unique_ptr<Client> client_;
  std::uint64_t run_ = 0;

  // Filled by the network thread, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::map<std::string, std::uint64_t, std::less<>> awaiting_;  // component -> the request id awaited
  std::map<std::string, ReplyMessage, std::less<>> replies_;     // component -> its reply to it
  std::map<std::string, std::string, std::less<>> nodes_;        // component -> the copy that claimed it
  std::uint64_t tick_awaited_ = 0;
  std::map<std::string, TickMessage, std::less<>> ticks_;        // component -> its answer to tick_awaited_
  std::map<std::string, std::string, std::less<>> tick_payloads_;
  std::map<std::string, std::uint64_t, std::less<>> last_reply_;  // component -> the last request id answered
  std::atomic<std::uint64_t> next_request_{1};
  std::atomic<bool> claimed_{false};
  struct Availability {
    std::string state;           // "online", "offline", or anything a stranger published
    bool fresh = false;          // published while this side was connected, not a retained one
    unsigned connection = 0;     // Client::connections() when it arrived
    std::chrono::steady_clock::time_point at;
  };
  std::map<std::string, Availability, std::less<>> availability_;
  std::vector<std::pair<std::string, bool>> doors_;
  std::uint64_t dropped_ = 0;

  // The executor's thread only.
  std::vector<Peer> peers_;
  exec::Executor* executor_ = nullptr;
  robot::EventSink forward_;
  robot::Duration now_{0};
  std::uint64_t tick_ = 0;  // the ticks sent
  WorldState changes_;  // to send with the next tick
  // The executor's ticks not sent (every awake component quiet): from, from + step, ..., last.
  std::uint64_t skipped_ = 0;
  robot::Duration skip_from_{0}, skip_step_{0}, skip_last_{0};
  std::vector<robot::Event> failures_;  // made up for dead components, delivered at the next advance
  bool bumper_pressed_ = false;
  std::set<std::string, std::less<>> bumper_on_, bumper_off_;  // the description's bumper events
  bool lost_ = false;
  std::string link_error_;
  std::optional<std::chrono::steady_clock::time_point> down_since_;
  unsigned connections_seen_ = 0;
  std::vector<robot::LoggedCommand> commands_;
  std::vector<robot::LoggedEvent> events_;
  std::vector<robot::AppliedFault> no_faults_;
  std::vector<HomeChange> home_changes_;
  RemoteStats stats_;
};

// The event that ends a component's command when the component is gone: the first of the
// command's answers that the description marks as a failure; empty for a command that expects no
// answer (a stop, a display's line) or that the description does not know.
std::string failure_event(const robot::RobotDescription& robot, std::string_view component, std::string_view verb);

}  // namespace midas::mqtt
