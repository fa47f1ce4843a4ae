#include "supervisor/mission.hpp"

#include <algorithm>
#include <set>

#include "common/files.hpp"
#include "pddl/parser.hpp"
#include "supervisor/mission_impl.hpp"
#include "supervisor/mission_run.hpp"
#include "supervisor/told_in_words.hpp"
#include "translate/handler_library.hpp"
#include "world/world_file.hpp"
#include "package/robot_package.hpp"
#include "package/typed_problem.hpp"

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
  m.pkg = package::load_robot_package(robot_dir);
  m.home = package::home_problem(m.pkg, "(and)");
  m.slot_values = package::slot_values(m.pkg, m.home);
  m.home_values = package::home_values(m.pkg);
  m.person = package::PersonText(m.pkg, m.home);
  for (const world::Item& it : m.world.items)
    if (!it.label.empty()) m.labels[it.name] = it.label;
  m.faults = robot::run_faults(m.world, m.options.faults, &m.robot);  // the world file's and --fault's
  m.routes = std::make_unique<world::RoutePlanner>(m.world);
  // Faults the robot cannot take are refused now, at their place, rather than at the run.
  if (m.options.robot && !m.options.robot->injects_faults()) {
    std::string why = m.options.robot->why_no_faults();
    if (!m.world.faults.empty()) throw InputError(Diagnostic{m.world.faults.front().where, why});
    if (!m.options.faults.empty()) throw InputError(Diagnostic{{"--fault", 0, 0}, why});
  }
}

Mission::~Mission() = default;

const world::World& Mission::world() const { return impl_->world; }

std::vector<Mission::Offered> Mission::offered_goals() const {
  const Impl& m = *impl_;
  // A request whose goal already holds at the start (the book put on the shelf it lies on) is
  // no suggestion.
  std::set<std::string> init;
  const pddl::Problem& home = m.home;
  for (const pddl::Atom& a : home.init) init.insert(pddl::to_string(m.domain, home, a));
  auto open = [&](const std::string& goal) {
    try {
      pddl::Problem p = package::with_goal(m.domain, home, goal);
      return std::any_of(p.goal.begin(), p.goal.end(), [&](const pddl::Literal& l) {
        return init.count(pddl::to_string(m.domain, p, l.atom)) == static_cast<std::size_t>(l.negated);
      });
    } catch (const InputError&) {
      return false;
    }
  };
  std::vector<Offered> out;
  for (package::Offer& o : package::offers(m.requests, m.slot_values, m.home_values, open))
    out.push_back({std::move(o.request), std::move(o.label), std::move(o.confirm)});
  return out;
}

std::vector<std::string> Mission::suggested_goals() const {
  std::vector<std::string> out;
  for (Offered& o : offered_goals()) out.push_back(std::move(o.request));
  return out;
}

void Mission::emergency_stop() { impl_->stop_requested = true; }

Mission::Read Mission::read_request(std::string_view goal) const {
  package::Understood u = package::understand(impl_->requests, goal, impl_->slot_values, impl_->home_values);
  return {u.said, u.by && u.by->urgent};
}

MissionReport Mission::run(std::string_view goal, MissionObserver& observer, int id) {
  // The person is told everything in the package's words (told_in_words.hpp).
  ToldInWords told(observer, impl_->person);
  MissionRun run(*impl_, goal, told, id);  // throws InputError for a request it cannot read
  observer.accepted(package::understand(impl_->requests, goal, impl_->slot_values, impl_->home_values).said);
  MissionReport report = run.run();
  for (std::string& m : report.messages) m = impl_->person.say(m);
  return report;
}

}  // namespace midas::supervisor
