#include "supervisor/mission.hpp"

#include <set>

#include "common/files.hpp"
#include "mqtt/broker.hpp"
#include "pddl/parser.hpp"
#include "supervisor/mission_impl.hpp"
#include "supervisor/mission_run.hpp"
#include "translate/handler_library.hpp"
#include "world/world_file.hpp"

namespace midas::supervisor {

std::string_view outcome_name(MissionOutcome o) {
  switch (o) {
    case MissionOutcome::GoalReached: return "goal reached";
    case MissionOutcome::GoalNotReached: return "goal not reached";
    case MissionOutcome::Unsolvable: return "no plan exists";
    case MissionOutcome::PlannerLimit: return "planner limit reached";
    case MissionOutcome::Stopped: return "stopped";
  }
  return "goal not reached";
}

Mission::Mission(const std::string& robot_dir, MissionOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.dir = robot_dir;
  m.options = std::move(options);
  m.domain_file = robot_dir + "/domain.pddl";
  m.domain_text = read_file(m.domain_file);
  m.domain = pddl::parse_domain(m.domain_text, m.domain_file);
  std::string handlers_file = robot_dir + "/handlers.yaml";
  m.library = translate::read_handler_library(read_file(handlers_file), handlers_file);
  m.world = world::load_world(robot_dir + "/world.yaml");
  m.faults = robot::run_faults(m.world, m.options.faults);  // the world file's and --fault's
  m.routes = std::make_unique<world::RoutePlanner>(m.world);
  if (!m.options.broker.empty()) {
    // InputError now rather than at the run: the URL, the login, the TLS files.
    mqtt::broker_options(m.options.broker, m.options.broker_settings);
    const char* why = "faults are injected into the in-process robot; with --broker, "
                      "stop a component or publish a door sensor's state instead (docs/mqtt.md)";
    if (!m.world.faults.empty()) throw InputError(Diagnostic{m.world.faults.front().where, why});
    if (!m.options.faults.empty()) throw InputError(Diagnostic{{"--fault", 0, 0}, why});
  }
}

Mission::~Mission() = default;

const world::World& Mission::world() const { return impl_->world; }

std::vector<std::string> Mission::suggested_goals() const {
  const world::World& w = impl_->world;
  std::vector<std::string> goals;
  for (const world::Item& item : w.items) {
    goals.push_back("bring " + item.name + " to the person");
    goals.push_back("hand " + item.name + " to the person");
    for (const world::Scene& scene : w.scenes)
      if (scene.name != item.scene) goals.push_back("put " + item.name + " on " + scene.name);
  }
  return goals;
}

void Mission::emergency_stop() { impl_->stop_requested = true; }

MissionReport Mission::run(std::string_view goal, MissionObserver& observer) {
  MissionRun run(*impl_, goal, observer);
  return run.run();
}

}  // namespace midas::supervisor
