#include "mqtt/component_node.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <random>

#include "common/diagnostic.hpp"
#include "mqtt/client.hpp"
#include "robot/sim_world.hpp"
#include "robot/faults.hpp"
#include "world/route.hpp"

namespace midas::mqtt {

struct ComponentNode::Hosted {
  enum class Stage { Probing, Serving, Refused };
  std::string name;
  Stage stage = Stage::Probing;
  std::optional<std::chrono::steady_clock::time_point> probe_sent;
  std::unique_ptr<robot::Component> component;
  std::unique_ptr<Client> client;
  std::map<std::uint64_t, std::string> replies;  // request id -> the reply sent (this run)
  std::vector<robot::Event> pending;             // emitted since the last tick answer
  std::string last_tick_answer;
  std::uint64_t answered_tick = 0;  // the tick last_tick_answer answers
};

namespace {

// The other processes' changes to the simulated world (a message's keys), applied whole or, when
// one of them is malformed (ProtocolError), not at all.
void take_changes(robot::SimWorld& sim, const WorldState& changes) {
  if (changes.empty()) return;
  robot::RobotState s = sim.state();
  apply_world(s, changes);
  sim.assign(s);
}

std::unique_ptr<robot::Component> make_component(const robot::RobotDescription& robot, const std::string& name,
                                                 robot::SimWorld& w, const world::RoutePlanner& planner,
                                                 const robot::SimTimings& timings, robot::EventSink sink) {
  robot::SimEnvironment env;
  env.routes = [&planner](world::Point2 a, world::Point2 b, const std::set<std::string>& closed) {
    return planner.route(a, b, closed);
  };
  env.approaches = [&planner](world::Point2 from, world::Point2 target, double within,
                              const std::set<std::string>& closed) { return planner.approach(from, target, within, closed); };
  env.timings = &timings;
  return robot::make_sim_component(robot::sim_spec(*robot.component(name), robot), w, env, std::move(sink));
}

std::string new_node_id() {
  std::random_device rd;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%08x%08x", rd(), rd());
  return buf;
}

}  // namespace

ComponentNode::ComponentNode(const world::World& world, NodeOptions options)
    : world_(world), options_(std::move(options)), node_(new_node_id()) {
  topics_.prefix = options_.prefix;
  std::vector<std::string> known;  // the description's components, in its order
  std::string names;
  const bool every = options_.components.empty();
  for (const robot::ComponentSpec& c : options_.robot.components) {
    known.push_back(c.name);
    names += c.name + ", ";
    if (every && !c.commands.empty()) options_.components.push_back(c.name);
  }
  for (const std::string& c : options_.components)
    if (std::find(known.begin(), known.end(), c) == known.end())
      throw InputError(Diagnostic{{"component", 0, 0}, "unknown component '" + c + "' (known: " + names + "all)"});
  routes_ = std::make_unique<world::RoutePlanner>(world_);
  sim_ = std::make_unique<robot::SimWorld>(world_);
  // In the robot's order, whatever the order given, so that a tick's answers are made as in process.
  for (const std::string& c : known) {
    if (std::find(options_.components.begin(), options_.components.end(), c) == options_.components.end()) continue;
    auto h = std::make_unique<Hosted>();
    h->name = c;
    Hosted* raw = h.get();
    h->component = make_component(options_.robot, c, *sim_, *routes_, options_.timings,
                                  [raw](const robot::Event& e) { raw->pending.push_back(e); });
    h->client = std::make_unique<Client>(options_.broker, unique_client_id("midas-" + c),
                                         Will{topics_.availability(c), "offline", true});
    h->client->subscribe(topics_.command(c));
    h->client->subscribe(topics_.probe(c));
    // One connection listens to what concerns the whole node: the clock, the owner's state.
    bool node_listener = hosted_.empty();
    if (node_listener) {
      h->client->subscribe(topics_.clock());
      h->client->subscribe(topics_.executor());
    }
    h->client->on_message([this, raw, node_listener](const std::string& topic, const std::string& payload) {
      std::lock_guard lock(mutex_);
      if (node_listener && topic == topics_.clock()) on_clock(payload);
      else if (node_listener && topic == topics_.executor()) on_executor(payload);
      else if (topic == topics_.probe(raw->name)) on_probe(*raw, payload);
      else on_command(*raw, payload);
    });
    h->client->on_connect([this, raw] {
      std::lock_guard lock(mutex_);
      if (raw->stage == Hosted::Stage::Serving) {
        raw->client->publish(topics_.availability(raw->name), "online", true);
      } else if (raw->stage == Hosted::Stage::Probing) {  // (again, after a reconnection)
        raw->probe_sent = std::chrono::steady_clock::now();
        raw->client->publish(topics_.probe(raw->name), encode(ProbeMessage{node_, false}));
      }
    });
    hosted_.push_back(std::move(h));
  }
  last_state_ = world_state(sim_->state());
}

ComponentNode::~ComponentNode() { stop(); }

void ComponentNode::start() {
  if (prober_.joinable()) return;
  stopping_ = false;
  for (auto& h : hosted_) h->client->start();
  prober_ = std::thread([this] { watch_probes(); });
}

void ComponentNode::stop() {
  if (prober_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    stop_probing_.notify_all();
    prober_.join();
  }
  for (auto& h : hosted_) {
    // A refused copy never said "online": the other copy's state is not this one's to change.
    if (h->client->connected() && h->stage == Hosted::Stage::Serving)
      h->client->publish(topics_.availability(h->name), "offline", true);
    h->client->stop();
  }
}

void ComponentNode::watch_probes() {
  const auto window = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(options_.probe_s));
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    auto now = std::chrono::steady_clock::now();
    for (auto& h : hosted_) {
      if (h->stage != Hosted::Stage::Probing || !h->probe_sent || now - *h->probe_sent < window) continue;
      h->stage = Hosted::Stage::Serving;  // nobody answered: this is the only copy
      h->client->publish(topics_.availability(h->name), "online", true);
    }
    stop_probing_.wait_for(lock, std::chrono::milliseconds(20));
  }
}

void ComponentNode::on_probe(Hosted& h, const std::string& payload) {
  ProbeMessage m;
  try {
    m = decode_probe(payload);
  } catch (const ProtocolError& e) {
    drop(h.name + ": dropped a malformed probe: " + e.what());
    return;
  }
  if (m.node == node_ || h.stage == Hosted::Stage::Refused) return;  // its own, or out of the game
  // Two copies probing at once: the smaller node id keeps its place, so that exactly one serves.
  bool other_first = m.serving || (h.stage == Hosted::Stage::Probing && m.node < node_);
  if (h.stage == Hosted::Stage::Probing && other_first) {
    h.stage = Hosted::Stage::Refused;
    if (fatal_.empty())
      fatal_ = "another copy of the " + h.name + " (node " + m.node + ") is " + (m.serving ? "serving" : "starting") +
               " on " + broker_text(options_.broker) + " under '" + options_.prefix +
               "/': two copies would both execute every command; stop the other one first";
    say(h.name + ": refused to serve: " + fatal_);
    return;
  }
  if (!m.serving) h.client->publish(topics_.probe(h.name), encode(ProbeMessage{node_, h.stage == Hosted::Stage::Serving}));
  else if (h.stage == Hosted::Stage::Serving)
    say(h.name + ": another copy (node " + m.node + ") says it serves too");  // both past their probes
}

bool ComponentNode::connected() const {
  return std::all_of(hosted_.begin(), hosted_.end(), [](const auto& h) { return h->client->connected(); });
}

bool ComponentNode::serving() const {
  std::lock_guard lock(mutex_);
  return std::all_of(hosted_.begin(), hosted_.end(),
                     [](const auto& h) { return h->stage == Hosted::Stage::Serving && h->client->connected(); });
}

std::string ComponentNode::fatal_error() const {
  for (const auto& h : hosted_)
    if (std::string e = h->client->fatal_error(); !e.empty()) return e;
  std::lock_guard lock(mutex_);
  return fatal_;
}

NodeStats ComponentNode::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::vector<std::uint64_t> ComponentNode::executed() const {
  std::lock_guard lock(mutex_);
  return executed_;
}

void ComponentNode::say(const std::string& line) {
  if (options_.log) *options_.log << line << std::endl;
}

// Like drop(), for a well-formed message of another run.
void ComponentNode::ignore(const std::string& line) {
  ++stats_.ignored;
  if (stats_.ignored <= 10) say(line);
  else if (stats_.ignored % 1000 == 0) say(line + " (" + std::to_string(stats_.ignored) + " ignored so far)");
}

// Counted always; told for the first ten, then every thousandth: a flood must not flood the log.
void ComponentNode::drop(const std::string& line) {
  ++stats_.malformed;
  if (stats_.malformed <= 10) say(line);
  else if (stats_.malformed % 1000 == 0) say(line + " (" + std::to_string(stats_.malformed) + " dropped so far)");
}

void ComponentNode::reset(std::uint64_t run) {
  run_ = run;
  ++stats_.runs;
  for (auto& h : hosted_) h->component.reset();  // they point into the old world
  sim_ = std::make_unique<robot::SimWorld>(world_);
  for (auto& h : hosted_) {
    Hosted* raw = h.get();
    h->component = make_component(options_.robot, h->name, *sim_, *routes_, options_.timings,
                                  [raw](const robot::Event& e) { raw->pending.push_back(e); });
    h->replies.clear();
    h->pending.clear();
    h->last_tick_answer.clear();
    h->answered_tick = 0;
  }
  ticked_ = false;
  last_tick_ = 0;
  last_t_ = robot::Duration{0};
  last_state_ = world_state(sim_->state());
  executed_.clear();
  say("run " + std::to_string(run) + ": the world as the world file describes it");
}

void ComponentNode::on_command(Hosted& h, const std::string& payload) {
  CommandMessage m;
  try {
    m = decode_command(payload, h.name);
  } catch (const ProtocolError& e) {
    drop(h.name + ": dropped a malformed command: " + e.what());
    return;
  }
  if (h.stage != Hosted::Stage::Serving) return;  // not yet (or never) this component's copy
  if (m.command.verb == kClaimVerb) return on_claim(h, m);
  if (m.run != run_ || run_ == 0) {
    ignore(h.name + ": ignored " + robot::command_text(m.command) + " of run " + std::to_string(m.run) +
           (run_ ? ": the node belongs to run " + std::to_string(run_) : ": no run has claimed the node"));
    return;
  }
  const std::uint64_t id = m.command.request_id;
  if (auto it = h.replies.find(id); it != h.replies.end()) {
    ++stats_.commands_repeated;
    say(h.name + ": repeat of #" + std::to_string(id) + ", answered again, not executed");
    h.client->publish(topics_.reply(h.name), it->second);
    return;
  }
  ReplyMessage reply{run_, id, true, {}, node_};
  try {
    h.component->command(m.command);
  } catch (const robot::CommandError& e) {
    reply.ok = false;
    reply.error = e.what();
  }
  ++stats_.commands_executed;
  executed_.push_back(id);
  say(h.name + ": " + robot::command_text(m.command) + (reply.ok ? "" : " refused: " + reply.error));
  std::string text = encode(reply);
  h.replies[id] = text;
  h.client->publish(topics_.reply(h.name), text);
}

void ComponentNode::on_claim(Hosted& h, const CommandMessage& m) {
  ReplyMessage reply{m.run, 0, true, {}, node_};
  if (m.run == 0) {
    reply.ok = false;
    reply.error = "a claim needs a run id other than 0";
  } else if (m.run != run_ && run_ != 0 && owner_active_) {
    reply.ok = false;
    reply.error = "the " + h.name + " belongs to run " + std::to_string(run_) +
                  ", whose executor is still active (another `midas run` on these components?)";
  } else {
    if (m.run != run_) reset(m.run);  // the world file's world again; the same run keeps its world
    owner_active_ = true;
  }
  if (!reply.ok) say(h.name + ": refused the claim of run " + std::to_string(m.run) + ": " + reply.error);
  h.client->publish(topics_.reply(h.name), encode(reply));
}

void ComponentNode::on_executor(const std::string& payload) {
  ExecutorState m;
  try {
    m = decode_executor(payload);
  } catch (const ProtocolError& e) {
    drop("executor: dropped a malformed state: " + std::string(e.what()));
    return;
  }
  if (m.run != run_ || run_ == 0) return;  // another run's (a refused executor's will)
  if (owner_active_ && !m.active) say("run " + std::to_string(run_) + ": its executor has ended; the node is free");
  owner_active_ = m.active;
}

void ComponentNode::on_clock(const std::string& payload) {
  ClockMessage m;
  try {
    m = decode_clock(payload);
  } catch (const ProtocolError& e) {
    drop("clock: dropped a malformed tick: " + std::string(e.what()));
    return;
  }
  if (m.run != run_ || run_ == 0) {
    ignore("clock: ignored tick " + std::to_string(m.tick) + " of run " + std::to_string(m.run) +
           (run_ ? ": the node belongs to run " + std::to_string(run_) : ": no run has claimed the node"));
    return;
  }
  if (ticked_ && m.tick <= last_tick_) {
    if (m.tick < last_tick_) return;  // an old tick, answered long ago
    ++stats_.ticks_repeated;
    for (auto& h : hosted_)
      if (h->stage == Hosted::Stage::Serving && h->answered_tick == m.tick)
        h->client->publish(topics_.tick(h->name), h->last_tick_answer);
    return;
  }
  if (m.steps && ticked_ && m.from <= last_t_) {  // time does not go back: not the executor's
    drop("clock: dropped tick " + std::to_string(m.tick) + ": its skipped ticks start before the last tick's time");
    return;
  }
  try {
    take_changes(*sim_, m.world);
  } catch (const ProtocolError& e) {
    drop("clock: " + std::string(e.what()));
  }
  WorldState before = last_state_;
  for (const auto& [k, v] : m.world) before[k] = v;
  // Only the awake components advance and answer; an idle one has nothing to do until commanded.
  std::vector<Hosted*> awake;
  for (auto& h : hosted_) {
    if (h->stage != Hosted::Stage::Serving) continue;  // another copy answers for it
    if (m.awake && std::find(m.awake->begin(), m.awake->end(), h->name) == m.awake->end()) continue;
    awake.push_back(h.get());
  }
  // The ticks the executor skipped while they were quiet, as in process: one advance per tick.
  for (std::uint64_t k = 0; k < m.steps; ++k)
    for (Hosted* h : awake) h->component->advance(m.from + m.step * static_cast<std::int64_t>(k));
  if (!m.home.empty()) {
    try {
      take_changes(*sim_, m.home);
    } catch (const ProtocolError& e) {
      drop("clock: " + std::string(e.what()));
    }
    for (const auto& [k, v] : m.home) before[k] = v;
  }
  for (Hosted* h : awake) {
    h->component->advance(m.t);
    WorldState after = world_state(sim_->state());
    TickMessage answer{run_, m.tick, std::move(h->pending), world_changes(before, after), node_};
    h->pending.clear();
    // Awake while it may send something unasked (a command in progress, an appliance warming up).
    const robot::Duration quiet = h->component->quiet_until(m.t);
    answer.busy = quiet != robot::Component::kNever;
    answer.quiet = answer.busy && quiet > m.t ? quiet : robot::Duration{0};
    before = std::move(after);
    h->last_tick_answer = encode(answer);
    h->answered_tick = m.tick;
    h->client->publish(topics_.tick(h->name), h->last_tick_answer);
  }
  last_state_ = std::move(before);
  last_tick_ = m.tick;
  last_t_ = m.t;
  ticked_ = true;
  ++stats_.ticks;
}

}  // namespace midas::mqtt
