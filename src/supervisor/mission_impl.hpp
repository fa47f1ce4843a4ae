#pragma once
// What a Mission holds between runs (private to src/supervisor): the robot's files as read, and
// the waypoints' connectivity.
#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <map>
#include <vector>

#include "package/person_text.hpp"
#include "package/robot_package.hpp"
#include "pddl/ast.hpp"
#include "robot/description.hpp"
#include "robot/faults.hpp"
#include "supervisor/mission.hpp"
#include "translate/handler_library.hpp"
#include "world/connectivity.hpp"
#include "world/home_graph.hpp"
#include "world/route.hpp"
#include "world/route_cache.hpp"
#include "world/world_model.hpp"

namespace midas::supervisor {

struct Mission::Impl {
  std::string dir;
  MissionOptions options;
  // The robot package as read (package/robot_package.hpp), and its parts by name.
  package::RobotPackage pkg;
  const std::string& domain_file = pkg.domain_file;
  const pddl::Domain& domain = pkg.domain;
  const translate::HandlerLibrary& library = pkg.library;
  const robot::RobotDescription& robot = pkg.robot;  // robot.yaml: components, commands, events
  const package::Requests& requests = pkg.requests;  // requests.yaml: what the person can ask
  const world::World& world = pkg.world;
  // The home's objects and initial state but the routes (package::home_problem), read once: what
  // requests, offers and the person's words are read against.
  pddl::Problem home;
  // The names the person may use for the home's objects, and the home's values ({person}).
  package::SlotValues slot_values;
  package::HomeValues home_values;
  // The world file's labels of its items: the person's words for them when words.yaml has none.
  std::map<std::string, std::string, std::less<>> labels;
  // The person's words for every name of the home: what the person is told says them.
  package::PersonText person;
  std::vector<robot::Fault> faults;
  // Built once: the inflated grid, and the waypoints' connectivity with every door open (geometry
  // only: which doors each route crosses; whether they are closed is the belief's business).
  std::unique_ptr<world::RoutePlanner> routes;
  // The connectivity routes every pair of waypoints (36 A* searches in examples/sam, most of the
  // constructor's time before): it is left to the first run that plans, so that a Mission built to
  // show the world, list goals or refuse a goal does not pay for it, and kept between processes
  // (world/route_cache.hpp, MIDAS_ROUTE_CACHE) since it changes only with the home's geometry.
  const world::Connectivity& connectivity() {
    std::call_once(connected_, [this] {
      connectivity_ = world::RouteCache::from_environment().connect(world, *routes, std::set<std::string>{});
    });
    return connectivity_;
  }
  // The home graph (world::HomeGraph) with those routes, built with them: each plan writes the
  // robot's state into it and binds it (the package's binding.yaml) to get the problem.
  world::HomeGraph& graph() {
    std::call_once(graphed_, [this] { graph_ = world::HomeGraph::from_world(world, connectivity()); });
    return graph_;
  }

  // Set by emergency_stop() from any thread or a signal handler; the run loop turns it into the
  // robot description's emergency event at the next tick, so that the scenario's AllStates block
  // stops the robot.
  std::atomic<bool> stop_requested{false};

 private:
  std::once_flag connected_;
  world::Connectivity connectivity_;
  std::once_flag graphed_;
  world::HomeGraph graph_;
};

}  // namespace midas::supervisor
