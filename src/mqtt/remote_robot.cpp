#include "mqtt/remote_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "mqtt/client.hpp"

namespace midas::mqtt {
namespace {

// The event of the robot description that reports a door open (or closed) and answers no command.
const robot::EventSpec* door_report(const robot::RobotDescription& robot, bool open) {
  using K = robot::Observation::Kind;
  for (const robot::ComponentSpec& c : robot.components)
    for (const robot::EventSpec& e : c.events)
      if (!e.failure && e.observes.kind == (open ? K::DoorOpen : K::DoorClosed)) return &e;
  return nullptr;
}

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

std::uint64_t new_run_id() {
  std::random_device rd;
  std::uint64_t id = (std::uint64_t(rd()) << 32) ^ rd() ^
                     std::uint64_t(std::chrono::system_clock::now().time_since_epoch().count());
  return id ? id : 1;
}

}  // namespace

std::string failure_event(const robot::RobotDescription& robot, std::string_view component, std::string_view verb) {
  const robot::ComponentSpec* c = robot.component(component);
  const robot::CommandSpec* cmd = c ? c->command(verb) : nullptr;
  if (!cmd || cmd->stop) return {};
  for (const std::string& a : cmd->answers)
    if (const robot::EventSpec* e = robot.event(a); e && e->failure) return a;
  return {};
}

RemoteRobot::RemoteRobot(const world::World& world, RemoteOptions options)
    : options_(std::move(options)), state_(robot::initial_state(world)), run_(new_run_id()) {
  topics_.prefix = options_.prefix;
  if (options_.robot.components.empty())
    throw std::invalid_argument("RemoteOptions::robot: a robot description with components is required");
  if (options_.components.empty())
    for (const robot::ComponentSpec& c : options_.robot.components)
      if (!c.commands.empty()) options_.components.push_back(c.name);
  for (const robot::ComponentSpec& c : options_.robot.components)
    for (const robot::EventSpec& e : c.events) {
      if (e.simulates == "bumper_pressed") bumper_on_.insert(e.name);
      if (e.simulates == "bumper_released") bumper_off_.insert(e.name);
    }
  for (const std::string& c : options_.components)  // in the robot's order, as the options give it
    if (std::none_of(peers_.begin(), peers_.end(), [&](const Peer& p) { return p.name == c; }))
      peers_.push_back(Peer{c});
  // The last will frees the components when this process dies without releasing them.
  client_ = std::make_unique<Client>(options_.broker, unique_client_id("midas-executor"),
                                     Will{topics_.executor(), encode(ExecutorState{run_, false}), true});
  client_->subscribe(options_.prefix + "/+/reply");
  client_->subscribe(options_.prefix + "/+/tick");
  client_->subscribe(options_.prefix + "/+/availability");
  client_->subscribe(options_.prefix + "/home/door/+");
  client_->on_message([this](const std::string& t, const std::string& p, bool retained) { on_message(t, p, retained); });
  client_->on_connect([this] {
    // After a reconnection: the broker sent the will on its way down (or lost the retained state).
    if (claimed_) client_->publish(topics_.executor(), encode(ExecutorState{run_, true}), true);
    arrived_.notify_all();
  });
}

RemoteRobot::~RemoteRobot() {
  release();
  client_->stop();
}

void RemoteRobot::release() {
  if (!claimed_.exchange(false)) return;
  client_->publish(topics_.executor(), encode(ExecutorState{run_, false}), true);
}

RemoteStats RemoteRobot::stats() const {
  std::lock_guard lock(mutex_);
  RemoteStats s = stats_;
  s.dropped = dropped_;
  return s;
}

bool RemoteRobot::answered(const robot::Command& c) const {
  const robot::ComponentSpec* spec = options_.robot.component(c.component);
  const robot::CommandSpec* cmd = spec ? spec->command(c.verb) : nullptr;
  return cmd && !cmd->stop && !cmd->answers.empty();
}

bool RemoteRobot::from_claimed(const std::string& component, const std::string& node, const std::string& topic) {
  auto it = nodes_.find(component);
  if (it == nodes_.end() || it->second.empty() || it->second == node) return true;
  drop(topic + ": from another copy of the " + component + " (node '" + node + "'; the one that was claimed is '" +
       it->second + "')");
  return false;
}

void RemoteRobot::drop(const std::string& why) {
  ++dropped_;
  if (options_.log && (dropped_ <= 10 || dropped_ % 1000 == 0))
    *options_.log << "midas: dropped MQTT message #" << dropped_ << ": " << why << std::endl;
}

void RemoteRobot::on_message(const std::string& topic, const std::string& payload, bool retained) {
  std::lock_guard lock(mutex_);
  try {
    if (std::string c = topics_.component_of(topic, "reply"); !c.empty()) {
      // Only the reply to the request awaited from this component, from the copy that was claimed.
      ReplyMessage r = decode_reply(payload);
      auto awaited = awaiting_.find(c);
      auto last = last_reply_.find(c);
      if (r.run != run_) {
        drop(topic + ": a reply of another run (" + std::to_string(r.run) + ")");
      } else if (awaited == awaiting_.end() || awaited->second != r.id) {
        bool repeat = last != last_reply_.end() && last->second == r.id;  // a late repeat of one taken
        if (!repeat) drop(topic + ": a reply to request #" + std::to_string(r.id) + ", which is not awaited from the " + c);
      } else if (from_claimed(c, r.node, topic)) {
        auto taken = replies_.find(c);
        if (taken == replies_.end()) replies_[c] = r;
        else if (taken->second.ok != r.ok || taken->second.error != r.error)
          drop(topic + ": a second, different reply to request #" + std::to_string(r.id) +
               " (another client publishes on the " + c + "'s topics; docs/mqtt.md, Security)");
      }
    } else if (std::string c = topics_.component_of(topic, "tick"); !c.empty()) {
      // Only the answer to the tick awaited; a late repeat of an older one is no news.
      TickMessage t = decode_tick(payload);
      if (t.run != run_) {
        drop(topic + ": an answer of another run (" + std::to_string(t.run) + ")");
      } else if (t.tick > tick_awaited_) {
        drop(topic + ": an answer to tick " + std::to_string(t.tick) + ", which was not sent yet");
      } else if (t.tick == tick_awaited_ && from_claimed(c, t.node, topic)) {
        auto taken = tick_payloads_.find(c);
        if (taken == tick_payloads_.end()) {
          tick_payloads_[c] = payload;
          ticks_[c] = std::move(t);
        } else if (taken->second != payload) {
          drop(topic + ": a second, different answer to tick " + std::to_string(t.tick) +
               " (another client publishes on the " + c + "'s topics; docs/mqtt.md, Security)");
        }
      }
    } else if (std::string c = topics_.component_of(topic, "availability"); !c.empty()) {
      availability_[c] = {payload, !retained, client_->connections(), Clock::now()};
    } else if (std::string d = topics_.door_of(topic); !d.empty()) {
      if (std::optional<bool> open = decode_door(payload)) doors_.emplace_back(d, *open);
      else drop(topic + ": neither open nor closed");
    }
  } catch (const ProtocolError& e) {
    drop(topic + ": " + e.what());
  }
  arrived_.notify_all();
}

void RemoteRobot::start() {
  client_->start();
  auto deadline = Clock::now() + seconds(options_.start_timeout_s);
  std::unique_lock lock(mutex_);
  auto missing = [&] {
    std::vector<std::string> out;
    for (const Peer& p : peers_) {
      auto it = availability_.find(p.name);
      if (it == availability_.end() || it->second.state != "online") out.push_back(p.name);
    }
    return out;
  };
  while (Clock::now() < deadline) {
    if (client_->connected() && missing().empty()) break;
    // A refused login or a failed TLS handshake: waiting would not help.
    if (std::string fatal = client_->fatal_error(); !fatal.empty()) throw std::runtime_error(fatal);
    arrived_.wait_for(lock, std::chrono::milliseconds(20));
  }
  connections_seen_ = client_->connections();
  if (!client_->connected()) {
    std::string why = client_->last_error();
    throw std::runtime_error("no connection to the MQTT broker at " + broker_text(options_.broker) + " within " +
                             seconds_text(options_.start_timeout_s) + (why.empty() ? "" : ": " + why));
  }
  if (std::vector<std::string> m = missing(); !m.empty()) {
    std::string names;
    for (const std::string& n : m) names += (names.empty() ? "" : ", ") + n;
    throw std::runtime_error("components not online on " + broker_text(options_.broker) + " (topic prefix '" +
                             options_.prefix + "'): " + names + "; start them with `midas component NAME --broker " +
                             broker_text(options_.broker) + "`");
  }
  lock.unlock();
  claim();
}

void RemoteRobot::claim() {
  auto where = [&] { return broker_text(options_.broker) + " (topic prefix '" + options_.prefix + "')"; };
  std::vector<std::pair<std::string, std::string>> claims;  // topic, payload
  {
    std::lock_guard lock(mutex_);
    for (const Peer& p : peers_) {
      awaiting_[p.name] = 0;
      replies_.erase(p.name);
      claims.emplace_back(topics_.command(p.name), encode(CommandMessage{run_, {p.name, kClaimVerb, {}, 0}}));
    }
  }
  auto send_all = [&] {
    for (const auto& [topic, payload] : claims) client_->publish(topic, payload);
  };
  send_all();
  Wait w = wait([&] { return replies_.size() == peers_.size(); }, send_all);
  std::string refused, silent;
  {
    std::lock_guard lock(mutex_);
    for (const Peer& p : peers_) {
      awaiting_.erase(p.name);
      last_reply_[p.name] = 0;
      auto r = replies_.find(p.name);
      if (r == replies_.end()) silent += (silent.empty() ? "" : ", ") + p.name;
      else if (!r->second.ok) refused += (refused.empty() ? "" : "; ") + p.name + ": " + r->second.error;
      else nodes_[p.name] = r->second.node;  // from now on, only this copy is listened to
    }
    replies_.clear();
  }
  claimed_ = true;  // some may have taken the claim: release() frees them if this run cannot go on
  if (w == Wait::LinkLost) {
    release();
    throw std::runtime_error("lost the connection to the MQTT broker at " + where() + " while claiming the components");
  }
  if (!refused.empty()) {
    release();
    throw std::runtime_error("the components on " + where() + " belong to another run: " + refused);
  }
  if (!silent.empty()) {
    release();
    throw std::runtime_error("components did not answer on " + where() + ": " + silent +
                             " (their 'online' may be left over from processes that are gone); start them with "
                             "`midas component NAME --broker " + broker_text(options_.broker) + "`");
  }
  client_->publish(topics_.executor(), encode(ExecutorState{run_, true}), true);
}

void RemoteRobot::connect(exec::Executor& executor) {
  executor_ = &executor;
  forward_ = [&executor](const robot::Event& e) { executor.post_event(e.name); };
}

robot::Duration RemoteRobot::now() const { return executor_ ? std::max(now_, executor_->now()) : now_; }

RemoteRobot::Peer* RemoteRobot::peer(const std::string& name) {
  for (Peer& p : peers_)
    if (p.name == name) return &p;
  return nullptr;
}

// A will is news of the component's death only if it came while this side was connected, and
// this side's connection has stayed up since for offline_grace_s. A broker that shuts down sends
// every client's will and then closes every connection, this side's too: what it said is then no
// news of the components, whose liveness the resent tick asks again once the broker is back (a
// component that does not answer it within answer_timeout_s is dead). A retained "offline",
// received on subscribing, is old news too.
bool RemoteRobot::offline(const std::string& component) const {
  auto it = availability_.find(component);
  if (it == availability_.end() || it->second.state != "offline" || !it->second.fresh) return false;
  if (!client_->connected() || client_->connections() != it->second.connection) return false;
  return Clock::now() - it->second.at >= seconds(options_.offline_grace_s);
}

std::vector<robot::DeadComponent> RemoteRobot::dead() const {
  std::vector<robot::DeadComponent> out;
  for (const Peer& p : peers_)
    if (p.dead) out.push_back({p.name, p.why, p.died_at});
  return out;
}

std::vector<std::string> RemoteRobot::dead_components() const {
  std::vector<std::string> out;
  for (const Peer& p : peers_)
    if (p.dead) out.push_back(p.name + ": " + p.why);
  return out;
}

// Waits until done() holds (checked under the lock), calling resend() every resend_s and at once
// after a reconnection. Timeout: the broker was reachable for answer_timeout_s without done().
// LinkLost: the broker has been unreachable for reconnect_timeout_s (counted across calls).
template <class Done, class Resend>
RemoteRobot::Wait RemoteRobot::wait(Done done, Resend resend) {
  auto answer_deadline = Clock::now() + seconds(options_.answer_timeout_s);
  auto next_resend = Clock::now() + seconds(options_.resend_s);
  std::unique_lock lock(mutex_);
  while (true) {
    if (done()) return Wait::Done;
    auto now = Clock::now();
    if (!client_->connected()) {
      if (!down_since_) down_since_ = now;
      if (now - *down_since_ >= seconds(options_.reconnect_timeout_s)) return Wait::LinkLost;
      if (!client_->fatal_error().empty()) return Wait::LinkLost;  // the client has stopped trying
    } else if (down_since_ || client_->connections() != connections_seen_) {
      // Back after an outage: what was sent meanwhile may be lost; send it again, and give the
      // components their full time to come back too.
      if (client_->connections() != connections_seen_) stats_.reconnections += client_->connections() - connections_seen_;
      down_since_.reset();
      connections_seen_ = client_->connections();
      answer_deadline = now + seconds(options_.answer_timeout_s);
      next_resend = now + seconds(options_.resend_s);
      lock.unlock();
      resend();
      ++stats_.resent;
      lock.lock();
      continue;
    } else if (now >= answer_deadline) {
      return Wait::Timeout;
    } else if (now >= next_resend) {
      next_resend = now + seconds(options_.resend_s);
      lock.unlock();
      resend();
      ++stats_.resent;
      lock.lock();
      continue;
    }
    arrived_.wait_for(lock, std::chrono::milliseconds(20));
  }
}

void RemoteRobot::lose_link() {
  if (lost_) return;
  lost_ = true;
  if (std::string fatal = client_->fatal_error(); !fatal.empty())
    link_error_ = fatal + "; the run was stopped";
  else
    link_error_ = "the MQTT broker at " + broker_text(options_.broker) + " could not be reached for " +
                  seconds_text(options_.reconnect_timeout_s) + "; the run was stopped";
  if (executor_) executor_->request_stop();
}

void RemoteRobot::fail(const Peer& p, std::uint64_t request, const std::string& reason) {
  std::string verb;
  for (auto it = commands_.rbegin(); it != commands_.rend(); ++it)
    if (it->command.request_id == request) {
      verb = it->command.verb;
      break;
    }
  std::string name = failure_event(options_.robot, p.name, verb);
  if (name.empty()) return;
  failures_.push_back({name, {{"reason", reason}, {"component", p.name}}, request});
}

void RemoteRobot::kill(Peer& p, const std::string& why) {
  if (p.dead) return;
  p.dead = true;
  p.why = why;
  p.died_at = now();
  if (p.outstanding) fail(p, p.outstanding, "the " + p.name + " " + why);
  p.outstanding = 0;
}

std::uint64_t RemoteRobot::send(robot::Command c) {
  Peer* p = peer(c.component);
  if (!p) {
    std::string known;
    for (const Peer& q : peers_) known += (known.empty() ? "" : ", ") + q.name;
    throw robot::CommandError("no component '" + c.component + "' (known: " + known + ")");
  }
  // The components are where they would be in process when the command comes: the ticks skipped
  // while they were quiet are sent first.
  catch_up();
  c.request_id = next_request_++;
  const std::uint64_t id = c.request_id;
  commands_.push_back({now(), c});
  ++stats_.commands;
  if (lost_) return id;  // the run is stopping; nothing reaches the components any more
  if (p->dead) {
    if (answered(c)) fail(*p, id, "the " + p->name + " " + p->why);
    return id;
  }
  const std::string topic = topics_.command(c.component);
  const std::string payload = encode(CommandMessage{run_, c});
  {
    std::lock_guard lock(mutex_);
    awaiting_[c.component] = id;
    replies_.erase(c.component);
  }
  p->awake = true;  // it may have something to do at the next tick
  p->quiet = robot::Duration{0};
  client_->publish(topic, payload);
  bool gone = false;
  Wait w = wait([&] { return replies_.count(c.component) > 0 || (gone = offline(c.component)); },
                [&] { client_->publish(topic, payload); });
  ReplyMessage reply;
  {
    std::lock_guard lock(mutex_);
    awaiting_.erase(c.component);
    last_reply_[c.component] = id;
    if (auto r = replies_.find(c.component); r != replies_.end()) {
      reply = r->second;
      replies_.erase(r);
      w = Wait::Done;
      gone = false;
    }
  }
  if (w == Wait::LinkLost) {
    lose_link();
    return id;
  }
  if (w == Wait::Timeout || gone) {
    if (answered(c)) p->outstanding = id;
    kill(*p, gone ? "went offline (its last will)"
                  : "did not answer command #" + std::to_string(id) + " within " + seconds_text(options_.answer_timeout_s));
    return id;
  }
  if (!reply.ok) throw robot::CommandError(reply.error);
  if (answered(c)) {
    p->outstanding = id;
    p->open.insert(id);
  }
  return id;
}

void RemoteRobot::deliver(const robot::Event& e) {
  if (bumper_on_.count(e.name)) bumper_pressed_ = true;
  if (bumper_off_.count(e.name)) bumper_pressed_ = false;
  for (Peer& p : peers_)
    if (e.request_id && p.outstanding == e.request_id) p.outstanding = 0;
  for (Peer& p : peers_)
    if (e.request_id) p.open.erase(e.request_id);
  events_.push_back({now_, e});
  if (forward_) forward_(e);
}

// One tick of the executor. Only the awake components (a command in progress) get it, and only
// when one of them may emit something now: while every awake one has said it stays quiet
// until later (quiet_until), or none is awake, the tick is not sent; the skipped ticks go with
// the next one sent, and each awake component is advanced at each of them there, as in process.
// Idle time costs no round trip, and the events still come at the ticks they come in process.
bool RemoteRobot::advance(robot::Duration now) {
  now_ = std::max(now_, now);
  if (lost_) return false;  // the simulated components do not move without the clock
  const std::uint64_t revision = state_.revision;

  // Home devices first: a door a sensor reports is part of the world the components see now.
  std::vector<std::pair<std::string, bool>> doors;
  std::vector<Peer*> gone;
  {
    std::lock_guard lock(mutex_);
    doors.swap(doors_);
    for (Peer& p : peers_)  // a last will counts whether or not the component is ticked
      if (!p.dead && offline(p.name)) gone.push_back(&p);
  }
  for (Peer* p : gone) kill(*p, "went offline (its last will)");
  WorldState home;
  for (const auto& [door, open] : doors) {
    auto known = state_.doors.find(door);
    if (known == state_.doors.end() || known->second == open) continue;
    known->second = open;
    ++state_.revision;
    home["door." + door] = open ? "true" : "false";
    home_changes_.push_back({now_, door, open});
    // As the robot description's door-sensor events say it (no event for it: nobody listens).
    if (const robot::EventSpec* e = door_report(options_.robot, open))
      deliver({e->name, {{e->observes.field.empty() ? std::string("door") : e->observes.field, door},
                         {"source", std::string("sensor")}}, 0});
  }

  bool any_awake = false, due = tick_ == 0 || !home.empty() || !options_.skip_idle;
  for (const Peer& p : peers_) {
    if (p.dead || (!p.awake && tick_ > 0 && options_.skip_idle)) continue;
    any_awake = true;
    if (p.quiet <= now_) due = true;
  }
  if (!any_awake) {  // nothing moves: the home's news waits for the next tick sent
    for (auto& [k, v] : home) changes_[k] = v;
    skipped_ = 0;
    ++stats_.skipped;
  } else if (!due && skipped_ < kMaxSkippedTicks && (skipped_ == 0 || (skipped_ == 1 && now_ > skip_last_) ||
                      (skipped_ > 1 && now_ - skip_last_ == skip_step_))) {
    if (skipped_ == 0) skip_from_ = now_;
    else if (skipped_ == 1) skip_step_ = now_ - skip_last_;
    skip_last_ = now_;
    ++skipped_;
    ++stats_.skipped;
  } else {
    send_tick(now_, home);
  }
  deliver_failures();
  return state_.revision != revision;
}

void RemoteRobot::catch_up() {
  if (skipped_ == 0 || lost_) return;
  const robot::Duration t = skip_last_;
  --skipped_;  // the ticks before the last one skipped go with it
  ++stats_.catch_ups;
  send_tick(t, {});
  deliver_failures();
}

void RemoteRobot::deliver_failures() {
  std::vector<robot::Event> failures;
  failures.swap(failures_);
  for (const robot::Event& e : failures) deliver(e);
}

void RemoteRobot::send_tick(robot::Duration t, const WorldState& home) {
  ++tick_;
  ++stats_.ticks;
  const bool first = tick_ == 1;
  {
    std::lock_guard lock(mutex_);
    // From now on only answers to this tick are taken.
    tick_awaited_ = tick_;
    ticks_.clear();
    tick_payloads_.clear();
  }
  std::vector<Peer*> awake;
  for (Peer& p : peers_)
    if (!p.dead && (p.awake || first || !options_.skip_idle)) awake.push_back(&p);
  ClockMessage clock{run_, tick_, t, first, first ? world_state(state_) : std::move(changes_)};
  changes_.clear();
  clock.awake.emplace();
  for (const Peer* p : awake) clock.awake->push_back(p->name);
  if (skipped_ > 0) {
    clock.from = skip_from_;
    clock.step = skipped_ > 1 ? skip_step_ : t - skip_from_;
    clock.steps = skipped_;
    skipped_ = 0;
  }
  if (!first) clock.home = home;
  const std::string payload = encode(clock);
  client_->publish(topics_.clock(), payload);
  auto answered_tick = [&](const Peer& p) {
    auto it = ticks_.find(p.name);
    return it != ticks_.end() && it->second.tick == tick_;
  };
  Wait w = wait(
      [&] {
        return std::all_of(awake.begin(), awake.end(),
                           [&](const Peer* p) { return p->dead || answered_tick(*p) || offline(p->name); });
      },
      [&] { client_->publish(topics_.clock(), payload); });
  if (w == Wait::LinkLost) {
    lose_link();
    return;
  }
  struct Answer {
    std::optional<TickMessage> tick;
    bool offline = false;
  };
  std::vector<Answer> answers;
  {
    std::lock_guard lock(mutex_);
    for (Peer* p : awake) {
      Answer a;
      if (answered_tick(*p)) {
        a.tick = std::move(ticks_[p->name]);
        ticks_.erase(p->name);
      } else {
        a.offline = offline(p->name);
      }
      answers.push_back(std::move(a));
    }
  }
  std::vector<robot::Event> events;
  for (std::size_t i = 0; i < awake.size(); ++i) {
    Peer& p = *awake[i];
    Answer& a = answers[i];
    if (p.dead) continue;
    if (!a.tick) {
      kill(p, a.offline ? "went offline (its last will)"
                        : "did not answer tick " + std::to_string(tick_) + " within " +
                              seconds_text(options_.answer_timeout_s));
      continue;
    }
    TickMessage& tm = *a.tick;
    p.awake = tm.busy;
    p.quiet = tm.quiet;
    try {
      apply_world(state_, tm.world);
    } catch (const ProtocolError& e) {
      std::lock_guard lock(mutex_);
      drop(topics_.tick(p.name) + ": " + e.what());
    }
    for (auto& [k, v] : tm.world) changes_[k] = v;
    for (robot::Event& e : tm.events) {
      // An event answers a command this component is carrying out, or none (a bumper, a hand).
      if (e.request_id && !p.open.count(e.request_id)) {
        std::lock_guard lock(mutex_);
        drop(topics_.tick(p.name) + ": " + e.name + " names request #" + std::to_string(e.request_id) + ", which the " +
             p.name + " is not carrying out");
        continue;
      }
      if (e.request_id) p.open.erase(e.request_id);
      events.push_back(std::move(e));
    }
  }
  for (const robot::Event& e : events) deliver(e);
}

void RemoteRobot::publish_world() {
  catch_up();  // the world as it is now, not as of the last tick sent
  client_->publish(topics_.world(), encode_world(world_state(state_)), true);
}

}  // namespace midas::mqtt
