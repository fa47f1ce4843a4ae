#pragma once
// The JSON shapes of the API (docs/web.md): the mission's plan, scenario, report, the world and
// its live snapshot, and the goals offered to the person.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/world_snapshot.hpp"
#include "supervisor/mission.hpp"
#include "world/route.hpp"
#include "world/world_model.hpp"

namespace midas::server {

double seconds(supervisor::Duration d);

// "goal_reached", ...: the API's key for an outcome.
std::string outcome_key(supervisor::MissionOutcome o);
// "goal reached", ...: in words.
std::string outcome_text(supervisor::MissionOutcome o);

// Steps with their state names; `route` is the line the base will drive, [[x, y], ...]: each
// drive's (a step naming two waypoints) route on the map when `routes` is given and finds one (doors as the world file says),
// else straight from waypoint to waypoint.
nlohmann::json plan_json(const supervisor::MissionPlan& plan, const world::World& world,
                         const world::RoutePlanner* routes = nullptr);
// Sequences with their states and transitions, AllStates apart.
nlohmann::json scenario_json(const scenario::Scenario& scenario);
nlohmann::json report_json(const supervisor::MissionReport& report);
// The static world: map (one string of '0'/'1' per grid row, top row first), rooms, doors,
// waypoints, scenes, items with label and icon, the person, the robot.
nlohmann::json world_json(const world::World& world);
nlohmann::json snapshot_json(const WorldSnapshot& snapshot, double time_s);

// A goal the person can pick, as the page offers it: what (the item), then where.
struct GoalChoice {
  std::string request;  // what is submitted: "bring the cup to the person"
  std::string item;     // the item it concerns; empty when none is named
  std::string place;    // the scene, room or waypoint it names; "person" for the person
  std::string place_kind;  // "person", "scene", "room", "waypoint" or "" (none found)
  std::string label;    // the choice in the person's words: "Bring it to me"
  std::string confirm;  // the request said back: "Bring the migraine tablets to me"
};
// Structures the mission's suggestions by the names of the world they mention. The package's
// words for them (`offered`, by request), when given, are their label and confirm sentence.
std::vector<GoalChoice> goal_choices(const std::vector<std::string>& suggestions, const world::World& world,
                                     const std::vector<supervisor::Mission::Offered>& offered = {});
nlohmann::json goals_json(const std::vector<GoalChoice>& choices, const world::World& world);

}  // namespace midas::server
