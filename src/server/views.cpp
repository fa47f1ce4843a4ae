#include "server/views.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

#include "scenario/handler_call.hpp"

namespace midas::server {
namespace {

using nlohmann::json;

// Lookups by name over the world's lists (plain data, no index needed at this size).
template <class T>
const T* named(const std::vector<T>& list, std::string_view name) {
  for (const T& x : list) {
    if (x.name == name) return &x;
  }
  return nullptr;
}

json point(world::Point2 p) { return json::array({p.x, p.y}); }

json polygon(const world::Polygon& poly) {
  json out = json::array();
  for (const auto& v : poly.vertices) out.push_back(point(v));
  return out;
}

std::string_view kind_name(scenario::StateKind k) {
  switch (k) {
    case scenario::StateKind::Initial: return "initial";
    case scenario::StateKind::Final: return "final";
    case scenario::StateKind::Normal: break;
  }
  return "normal";
}

json calls(const std::vector<scenario::HandlerCall>& cs) {
  json out = json::array();
  for (const auto& c : cs) out.push_back(scenario::print_handler_call(c));
  return out;
}

json state_json(const scenario::State& s) {
  json transitions = json::array();
  for (const auto& t : s.triggers) {
    json tr;
    if (t.kind == scenario::Trigger::Kind::Event) {
      tr["event"] = t.event;
    } else {
      tr["condition"] = scenario::print_handler_call(t.condition);
    }
    tr["next"] = t.next_state;  // empty: stays
    tr["note"] = t.note;
    tr["actions"] = calls(t.actions);
    transitions.push_back(std::move(tr));
  }
  return {{"name", s.name},           {"kind", kind_name(s.kind)},   {"note", s.note},
          {"on_entry", calls(s.on_entry)}, {"on_do", calls(s.on_do)}, {"on_exit", calls(s.on_exit)},
          {"transitions", std::move(transitions)}};
}

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  std::string w;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!w.empty()) out.push_back(std::move(w));
      w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) out.push_back(std::move(w));
  return out;
}

std::string readable(std::string name) {
  std::replace(name.begin(), name.end(), '-', ' ');
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

}  // namespace

double seconds(supervisor::Duration d) { return std::chrono::duration<double>(d).count(); }

std::string outcome_key(supervisor::MissionOutcome o) {
  switch (o) {
    case supervisor::MissionOutcome::GoalReached: return "goal_reached";
    case supervisor::MissionOutcome::GoalNotReached: return "goal_not_reached";
    case supervisor::MissionOutcome::Unsolvable: return "unsolvable";
    case supervisor::MissionOutcome::PlannerLimit: return "planner_limit";
    case supervisor::MissionOutcome::Stopped: return "stopped";
  }
  return "goal_not_reached";
}

std::string outcome_text(supervisor::MissionOutcome o) {
  switch (o) {
    case supervisor::MissionOutcome::GoalReached: return "Done: the goal is reached.";
    case supervisor::MissionOutcome::GoalNotReached: return "The robot could not reach the goal.";
    case supervisor::MissionOutcome::Unsolvable: return "This cannot be done in the apartment as it is.";
    case supervisor::MissionOutcome::PlannerLimit: return "The robot could not find a plan in time.";
    case supervisor::MissionOutcome::Stopped: return "Stopped by the emergency stop.";
  }
  return "";
}

json plan_json(const supervisor::MissionPlan& plan, const world::World& world, const world::RoutePlanner* routes) {
  json steps = json::array();
  json route = json::array();
  const std::set<std::string> closed = routes ? routes->closed_doors() : std::set<std::string>{};
  for (std::size_t i = 0; i < plan.plan.steps.size(); ++i) {
    const auto& s = plan.plan.steps[i];
    steps.push_back({{"index", i},
                     {"action", s.action},
                     {"args", s.args},
                     {"start", s.start},
                     {"duration", s.duration},
                     {"cost", s.cost},
                     {"state", i < plan.steps.size() ? plan.steps.first_state(i) : s.ground_name()},
                     {"person", i < plan.said.size() ? plan.said[i].person : ""},
                     {"engineer", i < plan.said.size() ? plan.said[i].engineer : ""}});
    // A step that names two waypoints of the home drives from the first to the last (the
    // domain's own words for a drive are the package's, not the page's).
    std::vector<const world::Waypoint*> wps;
    for (const auto& a : s.args) {
      if (const auto* w = named(world.waypoints, a)) wps.push_back(w);
    }
    if (wps.size() < 2 || wps.front() == wps.back()) continue;
    if (route.empty()) route.push_back(point(wps.front()->pose.at));
    if (routes) {
      if (auto r = routes->route(wps.front()->pose.at, wps.back()->pose.at, closed); r && r->points.size() > 2) {
        for (std::size_t k = 1; k + 1 < r->points.size(); ++k) route.push_back(point(r->points[k]));
      }
    }
    route.push_back(point(wps.back()->pose.at));
  }
  return {{"goal_request", plan.goal_request},
          {"goal_pddl", plan.goal_pddl},
          {"problem_pddl", plan.problem_pddl},
          {"cost", plan.cost},
          {"planning_seconds", plan.planning_seconds},
          {"steps", std::move(steps)},
          {"route", std::move(route)}};
}

json scenario_json(const scenario::Scenario& sc) {
  json sequences = json::array();
  for (const auto& seq : sc.sequences) {
    json states = json::array();
    for (const auto& st : seq.states) states.push_back(state_json(st));
    sequences.push_back({{"name", seq.name},
                         {"states", std::move(states)},
                         {"all_states", seq.all_states ? state_json(*seq.all_states) : json(nullptr)}});
  }
  json agents = json::array();
  for (const auto& a : sc.agents) {
    agents.push_back({{"name", a.name}, {"sequence", a.start_sequence}, {"priority", a.start_priority}});
  }
  return {{"name", sc.name}, {"sequences", std::move(sequences)}, {"agents", std::move(agents)}};
}

json report_json(const supervisor::MissionReport& r) {
  return {{"outcome", outcome_key(r.outcome)},
          {"outcome_text", outcome_text(r.outcome)},
          {"goal_pddl", r.goal_pddl},
          {"plan_length", r.plan_length},
          {"plan_cost", r.plan_cost},
          {"planning_seconds", r.planning_seconds},
          {"wall_seconds", r.wall_seconds},
          {"simulated_seconds", seconds(r.simulated)},
          {"distance_driven_m", r.distance_driven_m},
          {"final_state", r.final_state},
          {"failed_state", r.failed_state},
          {"cause", r.cause},
          {"messages", r.messages}};
}

json world_json(const world::World& w) {
  json rows = json::array();
  for (int r = 0; r < w.map.height; ++r) {
    std::string row(static_cast<std::size_t>(w.map.width), '0');
    for (int c = 0; c < w.map.width; ++c) {
      if (w.map.is_occupied(c, r)) row[static_cast<std::size_t>(c)] = '1';
    }
    rows.push_back(std::move(row));
  }
  json rooms = json::array();
  for (const auto& r : w.rooms) rooms.push_back({{"name", r.name}, {"label", readable(r.name)}, {"area", polygon(r.area)}});
  json doors = json::array();
  for (const auto& d : w.doors) {
    doors.push_back({{"name", d.name}, {"area", polygon(d.area)}, {"open", d.open}, {"rooms", d.rooms}});
  }
  json waypoints = json::array();
  for (const auto& p : w.waypoints) {
    waypoints.push_back({{"name", p.name}, {"x", p.pose.at.x}, {"y", p.pose.at.y}, {"theta", p.pose.theta}, {"room", p.room}});
  }
  json scenes = json::array();
  for (const auto& s : w.scenes) {
    scenes.push_back({{"name", s.name}, {"label", readable(s.name)}, {"waypoint", s.waypoint}, {"room", s.room}});
  }
  json items = json::array();
  for (const auto& i : w.items) {
    json item = {{"name", i.name},
                 {"label", i.label.empty() ? i.name : i.label},
                 {"icon", i.icon},
                 {"scene", i.scene},
                 {"waypoint", i.waypoint}};
    // Where it lies on the floor plan (its `at`, else its approach pose's), not its waypoint's.
    if (auto at = world::item_point(w, i)) item["x"] = at->x, item["y"] = at->y;
    items.push_back(std::move(item));
  }
  return {{"map",
           {{"width", w.map.width},
            {"height", w.map.height},
            {"resolution", w.map.resolution_m},
            {"origin", point(w.map.origin.at)},
            {"rows", std::move(rows)}}},
          {"rooms", std::move(rooms)},
          {"doors", std::move(doors)},
          {"waypoints", std::move(waypoints)},
          {"scenes", std::move(scenes)},
          {"items", std::move(items)},
          {"person", {{"name", w.person.name}, {"waypoint", w.person.waypoint}}},
          {"robot", {{"start", w.robot.start}, {"radius", w.robot.radius_m}}}};
}

json snapshot_json(const WorldSnapshot& s, double time_s) {
  json items = json::array();
  for (const auto& i : s.items) {
    json item = {{"name", i.name}, {"place", i.place}, {"scene", i.scene}, {"waypoint", i.waypoint}, {"missing", i.missing}};
    if (i.at) item["x"] = i.at->x, item["y"] = i.at->y;
    items.push_back(std::move(item));
  }
  json doors = json::array();
  for (const auto& d : s.doors) doors.push_back({{"name", d.name}, {"open", d.open}});
  return {{"time_s", time_s},
          {"robot", {{"x", s.robot.at.x}, {"y", s.robot.at.y}, {"theta", s.robot.theta}, {"waypoint", s.robot_waypoint}}},
          {"distance_driven_m", s.distance_driven_m},
          {"gripper_open", s.gripper_open},
          {"held", s.held},
          {"items", std::move(items)},
          {"doors", std::move(doors)}};
}

std::vector<GoalChoice> goal_choices(const std::vector<std::string>& suggestions, const world::World& world,
                                     const std::vector<supervisor::Mission::Offered>& offered) {
  std::vector<GoalChoice> out;
  for (const auto& request : suggestions) {
    GoalChoice g;
    g.request = request;
    const auto ws = words(request);
    std::size_t item_at = ws.size();
    for (std::size_t i = 0; i < ws.size(); ++i) {
      if (named(world.items, ws[i])) {
        g.item = ws[i];
        item_at = i;
        break;
      }
    }
    // The place: a name of the world after the item, else the person.
    for (std::size_t i = item_at == ws.size() ? 0 : item_at + 1; i < ws.size() && g.place_kind.empty(); ++i) {
      if (named(world.scenes, ws[i])) {
        g.place = ws[i], g.place_kind = "scene";
      } else if (named(world.rooms, ws[i])) {
        g.place = ws[i], g.place_kind = "room";
      } else if (named(world.waypoints, ws[i]) && ws[i] != world.person.waypoint) {
        g.place = ws[i], g.place_kind = "waypoint";
      }
    }
    if (g.place_kind.empty()) {
      for (const auto& w : ws) {
        if (w == "person" || w == "me" || w == world.person.name || w == world.person.waypoint) {
          g.place = "person", g.place_kind = "person";
        }
      }
    }
    // The label: the request with the item as "it" and the person as "me".
    std::ostringstream label;
    for (std::size_t i = 0; i < ws.size(); ++i) {
      std::string w = ws[i];
      if (i == item_at) w = "it";
      if (w == "person" && i > 0 && ws[i - 1] == "the") continue;
      if (w == "the" && i + 1 < ws.size() && ws[i + 1] == "person") w = "me";
      if (w == "person") w = "me";
      if (g.place_kind != "person" && w == g.place) {
        if (const auto* s = named(world.scenes, w)) w = "the " + readable(s->name);
        else if (const auto* r = named(world.rooms, w)) w = "the " + readable(r->name);
      }
      label << (i ? " " : "") << w;
    }
    g.label = label.str();
    if (!g.label.empty()) g.label[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(g.label[0])));
    for (const auto& o : offered)
      if (o.request == request) {
        g.label = o.label;
        g.confirm = o.confirm;
      }
    out.push_back(std::move(g));
  }
  return out;
}

json goals_json(const std::vector<GoalChoice>& choices, const world::World& world) {
  json goals = json::array();
  for (const auto& g : choices) {
    goals.push_back({{"request", g.request}, {"item", g.item}, {"place", g.place}, {"place_kind", g.place_kind}, {"label", g.label}, {"confirm", g.confirm}});
  }
  // The items the goals concern, in the world's order, with what the person reads and sees.
  json items = json::array();
  for (const auto& i : world.items) {
    bool offered = std::any_of(choices.begin(), choices.end(), [&](const GoalChoice& g) { return g.item == i.name; });
    if (!offered) continue;
    items.push_back({{"name", i.name}, {"label", i.label.empty() ? i.name : i.label}, {"icon", i.icon}});
  }
  return {{"goals", std::move(goals)}, {"items", std::move(items)}};
}

}  // namespace midas::server
