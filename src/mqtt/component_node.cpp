#include "mqtt/component_node.hpp"

#include <algorithm>

#include "common/diagnostic.hpp"
#include "mqtt/client.hpp"
#include "robot/faults.hpp"
#include "world/route.hpp"

namespace midas::mqtt {

struct ComponentNode::Hosted {
  std::string name;
  std::unique_ptr<robot::Component> component;
  std::unique_ptr<Client> client;
  std::map<std::uint64_t, std::string> replies;  // request id -> the reply sent (this run)
  std::vector<robot::Event> pending;             // emitted since the last tick answer
  std::string last_tick_answer;
};

namespace {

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

}  // namespace

ComponentNode::ComponentNode(const world::World& world, NodeOptions options)
    : world_(world), options_(std::move(options)) {
  topics_.prefix = options_.prefix;
  std::vector<std::string> known;  // the description's components, in its order
  std::string names;
  for (const robot::ComponentSpec& c : options_.robot.components) {
    known.push_back(c.name);
    names += c.name + ", ";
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
    if (hosted_.empty()) h->client->subscribe(topics_.clock());
    bool clock_listener = hosted_.empty();
    h->client->on_message([this, raw, clock_listener](const std::string& topic, const std::string& payload) {
      std::lock_guard lock(mutex_);
      if (clock_listener && topic == topics_.clock()) on_clock(payload);
      else on_command(*raw, payload);
    });
    h->client->on_connect([this, raw] { raw->client->publish(topics_.availability(raw->name), "online", true); });
    hosted_.push_back(std::move(h));
  }
  last_state_ = world_state(*sim_);
}

ComponentNode::~ComponentNode() { stop(); }

void ComponentNode::start() {
  for (auto& h : hosted_) h->client->start();
}

void ComponentNode::stop() {
  for (auto& h : hosted_) {
    if (h->client->connected()) h->client->publish(topics_.availability(h->name), "offline", true);
    h->client->stop();
  }
}

bool ComponentNode::connected() const {
  return std::all_of(hosted_.begin(), hosted_.end(), [](const auto& h) { return h->client->connected(); });
}

std::string ComponentNode::fatal_error() const {
  for (const auto& h : hosted_)
    if (std::string e = h->client->fatal_error(); !e.empty()) return e;
  return {};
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
  }
  ticked_ = false;
  last_tick_ = 0;
  last_state_ = world_state(*sim_);
  executed_.clear();
  say("run " + std::to_string(run) + ": the world as the world file describes it");
}

void ComponentNode::on_command(Hosted& h, const std::string& payload) {
  CommandMessage m;
  try {
    m = decode_command(payload, h.name);
  } catch (const ProtocolError& e) {
    ++stats_.malformed;
    say(h.name + ": dropped a malformed command: " + e.what());
    return;
  }
  if (m.run != run_) reset(m.run);
  const std::uint64_t id = m.command.request_id;
  if (auto it = h.replies.find(id); it != h.replies.end()) {
    ++stats_.commands_repeated;
    say(h.name + ": repeat of #" + std::to_string(id) + ", answered again, not executed");
    h.client->publish(topics_.reply(h.name), it->second);
    return;
  }
  ReplyMessage reply{run_, id, true, {}};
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

void ComponentNode::on_clock(const std::string& payload) {
  ClockMessage m;
  try {
    m = decode_clock(payload);
  } catch (const ProtocolError& e) {
    ++stats_.malformed;
    say("clock: dropped a malformed tick: " + std::string(e.what()));
    return;
  }
  if (m.run != run_) reset(m.run);
  if (ticked_ && m.tick <= last_tick_) {
    if (m.tick < last_tick_) return;  // an old tick, answered long ago
    ++stats_.ticks_repeated;
    for (auto& h : hosted_) h->client->publish(topics_.tick(h->name), h->last_tick_answer);
    return;
  }
  try {
    apply_world(*sim_, m.world);
  } catch (const ProtocolError& e) {
    ++stats_.malformed;
    say("clock: " + std::string(e.what()));
  }
  WorldState before = last_state_;
  for (const auto& [k, v] : m.world) before[k] = v;
  for (auto& h : hosted_) {
    h->component->advance(m.t);
    WorldState after = world_state(*sim_);
    TickMessage answer{run_, m.tick, std::move(h->pending), world_changes(before, after)};
    h->pending.clear();
    before = std::move(after);
    h->last_tick_answer = encode(answer);
    h->client->publish(topics_.tick(h->name), h->last_tick_answer);
  }
  last_state_ = std::move(before);
  last_tick_ = m.tick;
  ticked_ = true;
  ++stats_.ticks;
}

}  // namespace midas::mqtt
