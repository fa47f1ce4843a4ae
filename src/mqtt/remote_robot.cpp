#include "mqtt/remote_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "mqtt/client.hpp"

namespace midas::mqtt {
namespace {

using Clock = std::chrono::steady_clock;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// Commands that expect an answer event: not the stops, not the display.
bool answered(const robot::Command& c) { return c.verb != "stop" && c.component != "display"; }

std::uint64_t new_run_id() {
  std::random_device rd;
  std::uint64_t id = (std::uint64_t(rd()) << 32) ^ rd() ^
                     std::uint64_t(std::chrono::system_clock::now().time_since_epoch().count());
  return id ? id : 1;
}

}  // namespace

std::string failure_event(std::string_view component, std::string_view verb) {
  if (component == "base") return verb == "approach" ? "Base_ApproachFailed" : "Base_MoveFailed";
  if (component == "arm" || component == "gripper") return "Manus_ArmCommandFailed";
  if (component == "camera") return "Camera_ObjectNotFound";
  return {};
}

RemoteRobot::RemoteRobot(const world::World& world, RemoteOptions options)
    : options_(std::move(options)), world_(world), run_(new_run_id()) {
  topics_.prefix = options_.prefix;
  for (const std::string& c : options_.components)  // in the robot's order, as the options give it
    if (std::none_of(peers_.begin(), peers_.end(), [&](const Peer& p) { return p.name == c; }))
      peers_.push_back({c, false, {}, 0});
  client_ = std::make_unique<Client>(options_.broker, unique_client_id("midas-executor"));
  client_->subscribe(options_.prefix + "/+/reply");
  client_->subscribe(options_.prefix + "/+/tick");
  client_->subscribe(options_.prefix + "/+/availability");
  client_->subscribe(options_.prefix + "/home/door/+");
  client_->on_message([this](const std::string& t, const std::string& p) { on_message(t, p); });
  client_->on_connect([this] { arrived_.notify_all(); });
}

RemoteRobot::~RemoteRobot() { client_->stop(); }

void RemoteRobot::on_message(const std::string& topic, const std::string& payload) {
  std::lock_guard lock(mutex_);
  try {
    if (std::string c = topics_.component_of(topic, "reply"); !c.empty()) {
      ReplyMessage r = decode_reply(payload);
      if (r.run == run_) replies_[r.id] = r;
      else ++dropped_;
    } else if (std::string c = topics_.component_of(topic, "tick"); !c.empty()) {
      TickMessage t = decode_tick(payload);
      auto it = ticks_.find(c);
      // A late repeat of an older answer must not hide the current one.
      if (t.run != run_ || (it != ticks_.end() && it->second.tick > t.tick)) ++dropped_;
      else ticks_[c] = std::move(t);
    } else if (std::string c = topics_.component_of(topic, "availability"); !c.empty()) {
      availability_[c] = payload;
    } else if (std::string d = topics_.door_of(topic); !d.empty()) {
      if (std::optional<bool> open = decode_door(payload)) doors_.emplace_back(d, *open);
      else ++dropped_;
    }
  } catch (const ProtocolError&) {
    ++dropped_;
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
      if (it == availability_.end() || it->second != "online") out.push_back(p.name);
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

bool RemoteRobot::offline(const std::string& component) const {
  auto it = availability_.find(component);
  return it != availability_.end() && it->second == "offline";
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
  std::string name = failure_event(p.name, verb);
  if (name.empty()) return;
  failures_.push_back({name, {{"reason", reason}, {"component", p.name}}, request});
}

void RemoteRobot::kill(Peer& p, const std::string& why) {
  if (p.dead) return;
  p.dead = true;
  p.why = why;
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
  client_->publish(topic, payload);
  bool gone = false;
  Wait w = wait([&] { return replies_.count(id) > 0 || (gone = offline(c.component)); },
                [&] { client_->publish(topic, payload); });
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
  ReplyMessage reply;
  {
    std::lock_guard lock(mutex_);
    reply = replies_[id];
    replies_.erase(id);
  }
  if (!reply.ok) throw robot::CommandError(reply.error);
  if (answered(c)) p->outstanding = id;
  return id;
}

void RemoteRobot::deliver(const robot::Event& e) {
  if (e.name == "Base_BumperPressed") bumper_pressed_ = true;
  if (e.name == "Base_BumperReleased") bumper_pressed_ = false;
  for (Peer& p : peers_)
    if (e.request_id && p.outstanding == e.request_id) p.outstanding = 0;
  events_.push_back({now_, e});
  if (forward_) forward_(e);
}

bool RemoteRobot::advance(robot::Duration now) {
  now_ = std::max(now_, now);
  if (lost_) return false;  // the simulated components do not move without the clock
  const std::uint64_t revision = world_.revision();
  ++tick_;
  ++stats_.ticks;

  // Home devices first: a door a sensor reports is part of the world the components see now.
  std::vector<std::pair<std::string, bool>> doors;
  {
    std::lock_guard lock(mutex_);
    doors.swap(doors_);
    stats_.dropped = dropped_;
  }
  for (const auto& [door, open] : doors) {
    if (!world_.door(door) || world_.door_open(door) == open) continue;
    world_.set_door(door, open);
    changes_["door." + door] = open ? "true" : "false";
    home_changes_.push_back({now_, door, open});
    deliver({open ? "Home_DoorOpened" : "Home_DoorClosed", {{"door", door}, {"source", std::string("sensor")}}, 0});
  }

  ClockMessage clock{run_, tick_, now_, tick_ == 1, tick_ == 1 ? world_state(world_) : std::move(changes_)};
  changes_.clear();
  const std::string payload = encode(clock);
  client_->publish(topics_.clock(), payload);
  auto answered_tick = [&](const Peer& p) {
    auto it = ticks_.find(p.name);
    return it != ticks_.end() && it->second.tick == tick_;
  };
  Wait w = wait(
      [&] {
        return std::all_of(peers_.begin(), peers_.end(),
                           [&](const Peer& p) { return p.dead || answered_tick(p) || offline(p.name); });
      },
      [&] { client_->publish(topics_.clock(), payload); });
  if (w == Wait::LinkLost) {
    lose_link();
    return world_.revision() != revision;
  }
  struct Answer {
    std::optional<TickMessage> tick;
    bool offline = false;
  };
  std::vector<Answer> answers;
  {
    std::lock_guard lock(mutex_);
    for (Peer& p : peers_) {
      if (p.dead) continue;
      Answer a;
      if (answered_tick(p)) {
        a.tick = std::move(ticks_[p.name]);
        ticks_.erase(p.name);
      } else {
        a.offline = offline(p.name);
      }
      answers.push_back(std::move(a));
    }
  }
  std::size_t i = 0;
  std::vector<robot::Event> events;
  for (Peer& p : peers_) {
    if (p.dead) continue;
    Answer& a = answers[i++];
    if (!a.tick) {
      kill(p, a.offline ? "went offline (its last will)"
                        : "did not answer tick " + std::to_string(tick_) + " within " +
                              seconds_text(options_.answer_timeout_s));
      continue;
    }
    TickMessage& t = *a.tick;
    try {
      apply_world(world_, t.world);
    } catch (const ProtocolError&) {
      ++stats_.dropped;
    }
    for (auto& [k, v] : t.world) changes_[k] = v;
    for (robot::Event& e : t.events) events.push_back(std::move(e));
  }
  for (const robot::Event& e : events) deliver(e);
  std::vector<robot::Event> failures;
  failures.swap(failures_);
  for (const robot::Event& e : failures) deliver(e);
  return world_.revision() != revision;
}

void RemoteRobot::publish_world() { client_->publish(topics_.world(), encode_world(world_state(world_)), true); }

}  // namespace midas::mqtt
