#include "world/extract.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace midas::world {
namespace {

std::string q(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

struct Word {
  std::string text;  // lowercased
  std::size_t at;    // offset in the request
};

std::vector<Word> words_of(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) out.push_back(Word{lower(s.substr(start, i - start)), start});
  }
  // "me." or "shelf!" end a sentence: the punctuation is not part of the name.
  if (!out.empty()) {
    std::string& last = out.back().text;
    while (!last.empty() && (last.back() == '.' || last.back() == '!')) last.pop_back();
    if (last.empty()) out.pop_back();
  }
  return out;
}

[[noreturn]] void goal_error(std::size_t offset, std::string message) {
  throw InputError(Diagnostic{SourceLocation{"goal", 1, static_cast<int>(offset) + 1}, std::move(message)});
}

std::string problem_name(std::string_view request) {
  std::string out;
  for (char c : lower(request)) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (ok) out += c;
    else if (!out.empty() && out.back() != '-') out += '-';
    if (out.size() >= 60) break;
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  if (out.empty() || !(out[0] >= 'a' && out[0] <= 'z')) out = "request" + std::string(out.empty() ? "" : "-") + out;
  return out;
}

// Words [from, to) as a name: "the migraine tablets" -> "migraine tablets".
std::string phrase(const std::vector<Word>& w, std::size_t from, std::size_t to) {
  if (to > from + 1 && (w[from].text == "the" || w[from].text == "a" || w[from].text == "an" || w[from].text == "my"))
    ++from;
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + w[i].text;
  return out;
}

const Item& find_item(const World& world, const std::vector<Word>& w, std::size_t from, std::size_t to) {
  std::string name = phrase(w, from, to);
  for (const Item& it : world.items)
    if (it.name == name || lower(it.label) == name) return it;
  std::string known;
  for (const Item& it : world.items) known += (known.empty() ? "" : ", ") + it.name;
  goal_error(w[from].at, "unknown item " + q(name) + " (known items: " + (known.empty() ? "none" : known) + ")");
}

const Scene& find_scene(const World& world, const std::vector<Word>& w, std::size_t from, std::size_t to) {
  std::string name = phrase(w, from, to);
  for (const Scene& s : world.scenes)
    if (s.name == name) return s;
  std::string known;
  for (const Scene& s : world.scenes) known += (known.empty() ? "" : ", ") + s.name;
  goal_error(w[from].at, "unknown scene " + q(name) + " (known scenes: " + (known.empty() ? "none" : known) + ")");
}

// Whether words [i, n) are exactly `tail`.
bool ends_with(const std::vector<Word>& w, std::size_t i, std::initializer_list<const char*> tail) {
  if (w.size() - i != tail.size()) return false;
  for (const char* t : tail)
    if (w[i++].text != t) return false;
  return true;
}

// The index of a "to" that starts one of the tails (to the person | to me | to my mouth), or 0.
std::size_t recipient(const std::vector<Word>& w, bool mouth) {
  for (std::size_t i = 2; i < w.size(); ++i) {
    if (w[i].text != "to") continue;
    if (mouth ? ends_with(w, i, {"to", "my", "mouth"})
              : (ends_with(w, i, {"to", "the", "person"}) || ends_with(w, i, {"to", "me"})))
      return i;
  }
  return 0;
}

void check_pddl_goal(std::string_view s) {
  int depth = 0;
  bool any = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == ';') goal_error(i, "a PDDL goal given as a request cannot hold a comment");
    if (s[i] == '(') ++depth, any = true;
    if (s[i] == ')' && --depth < 0) goal_error(i, "this ')' closes nothing");
    if (depth == 0 && any && !std::isspace(static_cast<unsigned char>(s[i])) && s[i] != ')')
      goal_error(i, "text after the end of the PDDL goal");
  }
  if (depth > 0) goal_error(s.size(), "the PDDL goal is missing " + std::to_string(depth) + " ')'");
}

}  // namespace

std::vector<std::string> doors_crossed(const World& world, const std::vector<Point2>& line, double step_m) {
  std::vector<std::string> out;
  if (line.empty() || world.doors.empty()) return out;
  if (!(step_m > 0)) step_m = 0.05;
  auto visit = [&](Point2 p) {
    for (const Door& d : world.doors)
      if (inside(d.area, p) && std::find(out.begin(), out.end(), d.name) == out.end()) out.push_back(d.name);
  };
  visit(line.front());
  for (std::size_t i = 1; i < line.size(); ++i) {
    Point2 a = line[i - 1], b = line[i];
    double len = std::hypot(b.x - a.x, b.y - a.y);
    int n = static_cast<int>(std::ceil(len / step_m));
    for (int k = 1; k <= n; ++k) {
      double t = static_cast<double>(k) / n;
      visit({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return out;
}

bool reaches_handle(const Door& door, Point2 p) {
  if (!door.openable) return false;
  Point2 c = door.centre();
  return std::hypot(p.x - c.x, p.y - c.y) <= door.handle_reach_m + 1e-9;
}

int drive_time(const World& world, double length_m) {
  double t = std::ceil(length_m / world.robot.speed_m_s - 1e-9);
  return t < 1 ? 1 : t > 1e9 ? 1'000'000'000 : static_cast<int>(t);
}

Connectivity connect_waypoints(const World& world, const RoutePlanner& planner,
                               const std::optional<std::set<std::string>>& closed_doors) {
  std::set<std::string> closed = closed_doors ? *closed_doors : planner.closed_doors();
  const auto& wps = world.waypoints;
  std::vector<std::vector<std::optional<Connection>>> forward(wps.size(), std::vector<std::optional<Connection>>(wps.size()));
  Connectivity out;
  for (std::size_t i = 0; i < wps.size(); ++i)
    for (std::size_t j = i + 1; j < wps.size(); ++j) {
      auto r = planner.route(wps[i].pose.at, wps[j].pose.at, closed);
      if (!r) {
        out.unreachable.emplace_back(wps[i].name, wps[j].name);
        continue;
      }
      // The nearest third waypoint within the via radius, if any, takes the trip over.
      double best = std::numeric_limits<double>::infinity();
      std::size_t via = wps.size();
      for (std::size_t k = 0; k < wps.size(); ++k) {
        if (k == i || k == j) continue;
        double d = distance_to_polyline(wps[k].pose.at, r->points);
        if (d < world.via_radius_m && d < best) best = d, via = k;
      }
      if (via < wps.size()) {
        out.via.push_back({wps[i].name, wps[j].name, wps[via].name});
        continue;
      }
      std::vector<std::string> doors = doors_crossed(world, r->points);
      if (doors.size() > 1) {
        std::vector<std::string> entry = {wps[i].name, wps[j].name};
        entry.insert(entry.end(), doors.begin(), doors.end());
        out.many_doors.push_back(std::move(entry));
        continue;
      }
      int t = drive_time(world, r->length_m);
      std::vector<Point2> back(r->points.rbegin(), r->points.rend());
      forward[i][j] = Connection{wps[i].name, wps[j].name, r->length_m, t, r->points, doors};
      forward[j][i] = Connection{wps[j].name, wps[i].name, r->length_m, t, std::move(back), doors};
    }
  for (auto& row : forward)
    for (auto& c : row)
      if (c) out.paths.push_back(std::move(*c));
  return out;
}

Goal parse_goal(const World& world, std::string_view request) {
  Goal g;
  g.request = std::string(request);
  std::size_t first = 0;
  while (first < request.size() && std::isspace(static_cast<unsigned char>(request[first]))) ++first;
  if (first < request.size() && request[first] == '(') {
    check_pddl_goal(request);
    std::string_view body = request.substr(first);
    while (!body.empty() && std::isspace(static_cast<unsigned char>(body.back()))) body.remove_suffix(1);
    g.pddl = std::string(body);
    g.problem_name = "goal";
    return g;
  }
  std::vector<Word> w = words_of(request);
  if (w.empty()) goal_error(0, "the goal is empty: say what to do, e.g. 'bring migralgine to the person'");
  g.problem_name = problem_name(request);
  const std::string& verb = w[0].text;
  if (verb == "bring" || verb == "fetch") {
    if (std::size_t to = recipient(w, true)) {
      g.pddl = "(person-holds " + find_item(world, w, 1, to).name + ")";
      return g;
    }
    if (std::size_t to = recipient(w, false)) {
      if (world.person.waypoint.empty()) goal_error(w[to].at, "the world has no person to bring things to");
      g.pddl = "(position " + find_item(world, w, 1, to).name + " " + world.person.waypoint + ")";
      return g;
    }
  } else if (verb == "hand" || verb == "give") {
    if (std::size_t to = recipient(w, false)) {
      g.pddl = "(person-holds " + find_item(world, w, 1, to).name + ")";
      return g;
    }
  } else if (verb == "put" || verb == "place") {
    for (std::size_t i = w.size() - 1; i >= 2; --i)
      if ((w[i].text == "on" || w[i].text == "in" || w[i].text == "onto" || w[i].text == "into") && i + 1 < w.size()) {
        const Item& it = find_item(world, w, 1, i);
        const Scene& s = find_scene(world, w, i + 1, w.size());
        g.pddl = "(in-scene " + it.name + " " + s.name + ")";
        return g;
      }
  }
  goal_error(w[0].at, "cannot read the goal " + q(request) +
                          ": say 'bring ITEM to the person', 'hand ITEM to the person', 'put ITEM on SCENE', "
                          "or give a PDDL goal in parentheses");
}

std::string door_fact(const std::string& door, bool open) {
  return (open ? "(door-open " : "(door-closed ") + door + ")";
}

bool observed_predicate(std::string_view name) {
  static const std::set<std::string, std::less<>> written = {
      "mobile-base", "path", "path-through", "door-open", "door-closed", "door-handle", "arm-pose",
      "arm-transport", "arm-drop", "arm-hand-over", "approach-x-y-z", "approach-rx-ry-rz", "clamp-open",
      "not-clamp-open", "clamp-holds", "position", "scene-at", "in-scene", "person-at", "person-holds",
      "usr-selected-zone"};
  return written.count(name) > 0;
}

std::string write_problem(const World& world, const Connectivity& c, const Goal& goal, const ProblemState* state) {
  std::string o;
  auto flat = [](std::string s) {
    std::replace(s.begin(), s.end(), '\n', ' ');
    std::replace(s.begin(), s.end(), '\r', ' ');
    return s;
  };
  o += "; Generated by midas from " + flat(world.file) + " for the request: " + flat(goal.request) + "\n";
  o += "(define (problem " + goal.problem_name + ")\n  (:domain sam)\n  (:objects\n";
  auto line = [&](const std::vector<std::string>& names, const char* type) {
    if (names.empty()) return;
    o += "   ";
    for (const auto& n : names) o += " " + n;
    o += std::string(" - ") + type + "\n";
  };
  std::vector<const ArmPose*> poses = {&world.robot.arm.rest, &world.robot.arm.transport, &world.robot.arm.drop,
                                       &world.robot.arm.hand_over};
  for (const Scene& s : world.scenes) poses.push_back(&s.approach);
  for (const Item& it : world.items) poses.push_back(&it.approach);
  std::vector<std::string> wps, pos, rot, scenes, items, doors;
  auto add = [](std::vector<std::string>& v, const std::string& n) {
    if (!n.empty() && std::find(v.begin(), v.end(), n) == v.end()) v.push_back(n);
  };
  for (const Waypoint& p : world.waypoints) add(wps, p.name);
  if (state && state->here) add(wps, state->here->name);
  for (const ArmPose* p : poses) add(pos, p->position), add(rot, p->rotation);
  for (const Scene& s : world.scenes) add(scenes, s.name);
  for (const Item& it : world.items) add(items, it.name);
  for (const Door& d : world.doors) add(doors, d.name);
  line(wps, "point2D");
  line(pos, "point3D");
  line(rot, "rotation3D");
  line({world.robot.heading}, "angle");
  line(scenes, "scene");
  line(items, "item");
  line(doors, "door");
  o += "  )\n  (:init\n";
  auto fact = [&](const std::string& f) { o += "    " + f + "\n"; };
  const ArmPoses& arm = world.robot.arm;
  if (!state) {
    fact("(mobile-base " + world.robot.start + " " + world.robot.heading + ")");
    fact("(arm-pose " + arm.rest.position + " " + arm.rest.rotation + ")");
    fact("(not-clamp-open)");  // closed: empty, or on the item it holds
    if (!world.robot.holding.empty()) fact("(clamp-holds " + world.robot.holding + ")");
  } else {
    for (const std::string& f : state->facts)
      if (f.rfind("(position ", 0) != 0 && f.rfind("(in-scene ", 0) != 0) fact(f);
  }
  fact("(arm-transport " + arm.transport.position + " " + arm.transport.rotation + ")");
  fact("(arm-drop " + arm.drop.position + " " + arm.drop.rotation + ")");
  fact("(arm-hand-over " + arm.hand_over.position + " " + arm.hand_over.rotation + ")");
  for (const Scene& s : world.scenes) {
    fact("(approach-x-y-z " + s.name + " " + s.approach.position + ") (approach-rx-ry-rz " + s.name + " " +
         s.approach.rotation + ")");
    fact("(scene-at " + s.name + " " + s.waypoint + ")");
  }
  auto has_fact = [&](const std::string& f) {
    return std::find(state->facts.begin(), state->facts.end(), f) != state->facts.end();
  };
  for (const Item& it : world.items) {
    fact("(approach-x-y-z " + it.name + " " + it.approach.position + ") (approach-rx-ry-rz " + it.name + " " +
         it.approach.rotation + ")");
    if (state) {
      // Where the state says it lies: a position and, in a scene, the scene and its selection.
      std::string f;
      for (const std::string& s : state->facts)
        if (s.rfind("(position " + it.name + " ", 0) == 0) f = s;
      if (f.empty()) continue;
      for (const Scene& sc : world.scenes)
        if (has_fact("(in-scene " + it.name + " " + sc.name + ")"))
          f += " (in-scene " + it.name + " " + sc.name + ") (usr-selected-zone " + sc.name + " " + it.name + ")";
      fact(f);
      continue;
    }
    if (it.waypoint.empty()) continue;  // in the clamp
    std::string f = "(position " + it.name + " " + it.waypoint + ")";
    // The person's choice is scripted in simulation: every item in a scene is selectable there.
    if (!it.scene.empty()) f += " (in-scene " + it.name + " " + it.scene + ") (usr-selected-zone " + it.scene + " " + it.name + ")";
    fact(f);
  }
  if (!world.person.waypoint.empty()) fact("(person-at " + world.person.waypoint + ")");
  for (const Door& d : world.doors) {
    bool closed = state ? state->closed_doors.count(d.name) > 0 : !d.open;
    fact(door_fact(d.name, !closed));
  }
  for (const Door& d : world.doors)
    for (const Waypoint& p : world.waypoints)
      if (reaches_handle(d, p.pose.at)) fact("(door-handle " + d.name + " " + p.name + ")");
  std::vector<const Connection*> all;
  for (const Connection& p : c.paths) all.push_back(&p);
  if (state && state->here) {
    for (const Connection& p : state->here->links) all.push_back(&p);
    for (const std::string& d : state->here->handles) fact("(door-handle " + d + " " + state->here->name + ")");
  }
  for (const Connection* p : all)
    fact(p->doors.empty() ? "(path " + p->from + " " + p->to + ")"
                          : "(path-through " + p->from + " " + p->to + " " + p->doors.front() + ")");
  for (const Connection* p : all)
    fact("(= (drive-time " + p->from + " " + p->to + ") " + std::to_string(p->drive_time_s) + ")");
  for (const Door& d : world.doors)
      fact("(= (door-opening-time " + d.name + ") " + std::to_string(static_cast<long long>(std::ceil(d.opening_time_s - 1e-9))) + ")");
  fact("(= (total-cost) 0)");
  o += "  )\n  (:goal " + goal.pddl + ")\n  (:metric minimize (total-cost)))\n";
  return o;
}

std::string extract_problem(const World& world, std::string_view request,
                            const std::optional<std::set<std::string>>& closed_doors) {
  Goal goal = parse_goal(world, request);
  RoutePlanner planner(world);
  return write_problem(world, connect_waypoints(world, planner, closed_doors), goal);
}

}  // namespace midas::world
