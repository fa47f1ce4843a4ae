#include "world/world_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <tuple>


#include "common/yaml_reader.hpp"
#include "common/files.hpp"
#include "world/occupancy_map.hpp"
#include "world/route.hpp"

namespace midas::world {
namespace {

std::string q(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}


class WorldReader {
 public:
  WorldReader(std::string_view text, const std::string& file, const MapLoader& loader)
      : file_(file), loader_(loader), yaml_(text, file, 32) {}  // parses: a syntax error throws here

  World read() {
    const yaml::Node& root = yaml_.root();
    if (!root.is_map()) yaml_.fail(at(root), "a world file is a YAML mapping with 'map', 'robot', 'person' and 'waypoints'");
    keys(root, {"map", "via_radius", "robot", "person", "rooms", "doors", "forbidden", "waypoints", "scenes", "items",
                "faults"},
         "the world file");
    World w;
    w.file = file_;
    if (auto m = text(required(root, "map", "the world file"), "map")) {
      std::filesystem::path p(*m);
      if (p.is_relative()) p = std::filesystem::path(file_).parent_path() / p;
      w.map_file = p.lexically_normal().string();
    }
    if (const yaml::Node& n = root["via_radius"])
      if (auto v = number(n, "via_radius"); v && check(n, *v >= 0, "'via_radius' should not be negative")) w.via_radius_m = *v;
    rooms(list(root["rooms"], "rooms"), w);
    doors(list(root["doors"], "doors"), w);
    forbidden(list(root["forbidden"], "forbidden"), w);
    const yaml::Node& wps = required(root, "waypoints", "the world file");
    waypoints(list(wps, "waypoints"), w);
    if (wps.defined() && wps.is_sequence() && wps.size() == 0) report(wps, "'waypoints' is empty: the base needs somewhere to go");
    scenes(list(root["scenes"], "scenes"), w);
    items(list(root["items"], "items"), w);
    robot(required(root, "robot", "the world file"), w);
    person(required(root, "person", "the world file"), w);
    faults(list(root["faults"], "faults"), w);
    references(w);
    reach_checks(w);
    if (!w.map_file.empty()) map_checks(w);
    yaml_.finish();
    return w;
  }

 private:
  // ---- reporting -------------------------------------------------------------------------
  // Reporting, locations and the keys of a mapping: the YAML helper's (common/yaml_reader.hpp).
  void report(const SourceLocation& where, std::string message) { yaml_.report(where, std::move(message)); }
  void report(const yaml::Node& n, std::string message) { report(at(n), std::move(message)); }
  bool check(const yaml::Node& n, bool ok, std::string message) {
    if (!ok) report(n, std::move(message));
    return ok;
  }
  SourceLocation at(const yaml::Node& n) const { return yaml_.at(n); }

  // ---- fields ----------------------------------------------------------------------------
  void keys(const yaml::Node& map, std::initializer_list<const char*> allowed, const std::string& where) {
    yaml_.keys(map, allowed, where);
  }
  // The node at `key`, or an undefined node after reporting that it is missing.
  const yaml::Node& required(const yaml::Node& map, const char* key, const std::string& where) {
    const yaml::Node& n = map[key];
    if (!n) report(map, where + " has no " + q(key));
    return n;
  }
  std::optional<std::string> text(const yaml::Node& n, const std::string& field) {
    if (!n.defined()) return std::nullopt;
    if (!n.is_scalar() || n.scalar().empty()) {
      report(n, q(field) + " should be a single value");
      return std::nullopt;
    }
    return n.scalar();
  }
  std::optional<std::string> name(const yaml::Node& n, const std::string& field) {
    auto s = text(n, field);
    if (s && !is_world_name(*s)) {
      report(n, q(field) + " " + q(*s) +
                    " is not a name (a lowercase letter, then lowercase letters, digits, '-' or '_')");
      return std::nullopt;
    }
    return s;
  }
  std::optional<double> number(const yaml::Node& n, const std::string& field) {
    if (!n.is_scalar()) {
      report(n, q(field) + " should be a number");
      return std::nullopt;
    }
    std::optional<double> read = n.number();
    if (!read) {
      report(n, q(field) + " should be a number, not " + q(n.scalar()));
      return std::nullopt;
    }
    double v = *read;
    if (!std::isfinite(v)) {
      report(n, q(field) + " should be a finite number, not " + q(n.scalar()));
      return std::nullopt;
    }
    return v;
  }
  std::optional<bool> boolean(const yaml::Node& n, const std::string& field) {
    if (n.is_scalar()) {
      const std::string& s = n.scalar();
      if (s == "true" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "no" || s == "off") return false;
    }
    report(n, q(field) + " should be true or false");
    return std::nullopt;
  }
  // A sequence of `count` numbers.
  std::optional<std::vector<double>> numbers(const yaml::Node& n, const std::string& field, std::size_t count,
                                             const char* shape) {
    if (!n.is_sequence() || n.size() != count) {
      report(n, q(field) + " should be " + shape);
      return std::nullopt;
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
      auto v = number(n[i], field);
      if (!v) return std::nullopt;
      out.push_back(*v);
    }
    return out;
  }
  std::optional<Polygon> polygon(const yaml::Node& n, const std::string& field) {
    if (!n.is_sequence()) {
      report(n, q(field) + " should be a list of [x, y] vertices");
      return std::nullopt;
    }
    Polygon p;
    for (std::size_t i = 0; i < n.size(); ++i) {
      auto v = numbers(n[i], field, 2, "a list of [x, y] vertices");
      if (!v) return std::nullopt;
      p.vertices.push_back(Point2{(*v)[0], (*v)[1]});
    }
    if (p.vertices.size() < 3) {
      report(n, q(field) + " has " + std::to_string(p.vertices.size()) + " vertices; a polygon needs at least 3");
      return std::nullopt;
    }
    return p;
  }
  // The entries of a list; none (reported) when `n` is something else, none when it is absent.
  const std::vector<yaml::Node>& list(const yaml::Node& n, const std::string& field) {
    if (n.defined() && !n.is_null() && !n.is_sequence()) report(n, q(field) + " should be a list");
    return n.items();
  }
  bool entry(const yaml::Node& n, const std::string& field) {
    if (n.is_map()) return true;
    report(n, "each entry of " + q(field) + " should be a mapping with a 'name'");
    return false;
  }
  // An approach pose, or (`named`) an entry of robot.arm.poses, which has a name besides.
  ArmPose arm_pose(const yaml::Node& n, const std::string& field, bool named = false) {
    ArmPose p;
    if (!n.defined()) return p;
    if (!n.is_map()) {
      report(n, q(field) + " should be a mapping {position, rotation, xyz, rpy}");
      return p;
    }
    if (named)
      keys(n, {"name", "position", "rotation", "xyz", "rpy"}, "an arm pose");
    else
      keys(n, {"position", "rotation", "xyz", "rpy"}, q(field));
    p.position = name(required(n, "position", q(field)), field + ".position").value_or("");
    p.rotation = name(required(n, "rotation", q(field)), field + ".rotation").value_or("");
    if (const yaml::Node& v = n["xyz"])
      if (auto xs = numbers(v, field + ".xyz", 3, "[x, y, z] in metres")) p.xyz = Point3{(*xs)[0], (*xs)[1], (*xs)[2]};
    if (const yaml::Node& v = n["rpy"])
      if (auto xs = numbers(v, field + ".rpy", 3, "[roll, pitch, yaw] in radians")) p.rpy = Point3{(*xs)[0], (*xs)[1], (*xs)[2]};
    arm_names(p, n);
    if (n["xyz"]) poses_.push_back({p.xyz, n["xyz"]});  // within the arm's reach? (reach_checks)
    return p;
  }

  // ---- PDDL names --------------------------------------------------------------------------
  // Waypoints, scenes, items, arm positions and rotations and the heading are all objects of one
  // PDDL problem: a name may stand for one thing only.
  void claim(const std::string& name, const std::string& kind, const SourceLocation& where, const yaml::Node& n) {
    if (name.empty()) return;
    auto [it, fresh] = objects_.emplace(name, std::make_pair(kind, where));
    if (!fresh)
      report(n, kind + " " + q(name) + " has the name of the " + it->second.first + " at line " +
                    std::to_string(it->second.second.line));
  }
  // An arm position (or rotation) may be named by several poses only if they agree on its value.
  void arm_names(const ArmPose& p, const yaml::Node& n) {
    auto same = [](const Point3& a, const Point3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    auto one = [&](const std::string& nm, const Point3& value, std::map<std::string, Point3>& seen, const char* kind) {
      if (nm.empty()) return;
      auto it = seen.find(nm);
      if (it == seen.end()) {
        seen.emplace(nm, value);
        claim(nm, kind, at(n), n);
      } else if (!same(it->second, value)) {
        report(n, std::string(kind) + " " + q(nm) + " is given two different values");
      }
    };
    one(p.position, p.xyz, positions_, "arm position");
    one(p.rotation, p.rpy, rotations_, "arm rotation");
  }

  template <class T>
  bool unique(const std::vector<T>& items, const std::string& nm, const char* kind, const yaml::Node& n) {
    for (const T& x : items)
      if (x.name == nm) {
        report(n, std::string(kind) + " " + q(nm) + " is defined twice (first at line " +
                      std::to_string(x.where.line) + ")");
        return false;
      }
    return true;
  }

  // ---- sections ----------------------------------------------------------------------------
  void rooms(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "rooms")) continue;
      keys(n, {"name", "area"}, "a room");
      auto nm = name(required(n, "name", "a room"), "name");
      auto area = polygon(required(n, "area", "a room"), "area");
      if (!nm || !unique(w.rooms, *nm, "room", n)) continue;
      w.rooms.push_back(Room{*nm, area.value_or(Polygon{}), at(n)});
    }
  }
  void doors(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "doors")) continue;
      keys(n, {"name", "area", "open", "rooms", "opening_time", "openable", "handle_reach", "sensor"}, "a door");
      auto nm = name(required(n, "name", "a door"), "name");
      auto area = polygon(required(n, "area", "a door"), "area");
      Door d;
      if (const yaml::Node& o = n["open"]) d.open = boolean(o, "open").value_or(true);
      if (const yaml::Node& o = n["openable"]) d.openable = boolean(o, "openable").value_or(true);
      if (const yaml::Node& o = n["sensor"]) d.sensor = boolean(o, "sensor").value_or(false);
      if (const yaml::Node& v = n["opening_time"])
        if (auto x = number(v, "opening_time"); x && check(v, *x > 0 && *x < 1e6, "'opening_time' should be positive (seconds)"))
          d.opening_time_s = *x;
      if (const yaml::Node& v = n["handle_reach"])
        if (auto x = number(v, "handle_reach"); x && check(v, *x >= 0 && *x < 1e3, "'handle_reach' should not be negative (metres)"))
          d.handle_reach_m = *x;
      if (const yaml::Node& r = n["rooms"]) {
        if (!r.is_sequence()) report(r, "'rooms' should be a list of room names");
        else
          for (const yaml::Node& x : r.items())
            if (auto rn = name(x, "rooms")) d.rooms.push_back(*rn), door_rooms_.push_back({*rn, x});
      }
      if (!nm || !unique(w.doors, *nm, "door", n)) continue;
      d.name = *nm;
      d.area = area.value_or(Polygon{});
      d.where = at(n);
      w.doors.push_back(std::move(d));
    }
  }
  void forbidden(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "forbidden")) continue;
      keys(n, {"name", "area"}, "a forbidden zone");
      auto nm = name(required(n, "name", "a forbidden zone"), "name");
      auto area = polygon(required(n, "area", "a forbidden zone"), "area");
      if (!nm || !unique(w.forbidden, *nm, "forbidden zone", n)) continue;
      w.forbidden.push_back(ForbiddenZone{*nm, area.value_or(Polygon{}), at(n)});
    }
  }
  void waypoints(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "waypoints")) continue;
      keys(n, {"name", "pose", "room"}, "a waypoint");
      auto nm = name(required(n, "name", "a waypoint"), "name");
      Waypoint p;
      bool placed = false;
      if (const yaml::Node& pose = required(n, "pose", "a waypoint"))
        if (auto v = numbers(pose, "pose", 3, "[x, y, theta]")) p.pose = Pose2{{(*v)[0], (*v)[1]}, (*v)[2]}, placed = true;
      if (const yaml::Node& r = n["room"])
        if (auto rn = name(r, "room")) p.room = *rn, room_refs_.push_back({*rn, r});
      if (!nm || !unique(w.waypoints, *nm, "waypoint", n)) continue;
      p.name = *nm;
      p.where = at(n);
      claim(p.name, "waypoint", p.where, n);
      w.waypoints.push_back(std::move(p));
      waypoint_nodes_.push_back(placed ? n : yaml::Node());
    }
  }
  void scenes(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "scenes")) continue;
      keys(n, {"name", "waypoint", "approach", "room"}, "a scene");
      auto nm = name(required(n, "name", "a scene"), "name");
      Scene s;
      if (auto wp = name(required(n, "waypoint", "a scene"), "waypoint")) s.waypoint = *wp, waypoint_refs_.push_back({*wp, n["waypoint"]});
      s.approach = arm_pose(required(n, "approach", "a scene"), "approach");
      if (const yaml::Node& r = n["room"])
        if (auto rn = name(r, "room")) s.room = *rn, room_refs_.push_back({*rn, r});
      if (!nm || !unique(w.scenes, *nm, "scene", n)) continue;
      s.name = *nm;
      s.where = at(n);
      claim(s.name, "scene", s.where, n);
      w.scenes.push_back(std::move(s));
    }
  }
  void items(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!entry(n, "items")) continue;
      keys(n, {"name", "label", "icon", "scene", "waypoint", "approach", "at"}, "an item");
      auto nm = name(required(n, "name", "an item"), "name");
      Item it;
      if (const yaml::Node& l = n["label"]) it.label = text(l, "label").value_or("");
      if (const yaml::Node& i = n["icon"]) it.icon = text(i, "icon").value_or("");
      if (const yaml::Node& s = n["scene"])
        if (auto sn = name(s, "scene")) it.scene = *sn;
      if (const yaml::Node& p = n["waypoint"])
        if (auto wn = name(p, "waypoint")) it.waypoint = *wn, waypoint_refs_.push_back({*wn, p});
      it.approach = arm_pose(required(n, "approach", "an item"), "approach");
      if (const yaml::Node& v = n["at"])
        if (auto xs = numbers(v, "at", 3, "[x, y, z] in metres, ahead, left and up of the base at the item's waypoint"))
          it.at = Point3{(*xs)[0], (*xs)[1], (*xs)[2]};
      if (!nm || !unique(w.items, *nm, "item", n)) continue;
      it.name = *nm;
      if (it.label.empty()) it.label = it.name;
      it.where = at(n);
      claim(it.name, "item", it.where, n);
      w.items.push_back(std::move(it));
      item_nodes_.push_back(n);
    }
  }
  void robot(const yaml::Node& n, World& w) {
    if (!n.defined()) return;
    if (!n.is_map()) return report(n, "'robot' should be a mapping {start, radius, speed, arm, ...}");
    keys(n, {"start", "heading", "radius", "speed", "arm_speed", "arm", "holds"}, "'robot'");
    if (const yaml::Node& h = n["holds"])
      if (auto s = name(h, "holds")) w.robot.holding = *s, holds_ = h;
    if (auto s = name(required(n, "start", "'robot'"), "start")) w.robot.start = *s, waypoint_refs_.push_back({*s, n["start"]});
    if (const yaml::Node& h = n["heading"])
      if (auto s = name(h, "heading")) w.robot.heading = *s;
    claim(w.robot.heading, "angle", n["heading"] ? at(n["heading"]) : at(n), n["heading"] ? n["heading"] : n);
    auto positive = [&](const char* key, double& out) {
      if (const yaml::Node& v = n[key])
        if (auto x = number(v, key); x && check(v, *x > 0, q(key) + " should be positive")) out = *x;
    };
    if (const yaml::Node& v = n["radius"])
      if (auto x = number(v, "radius"); x && check(v, *x >= 0, "'radius' should not be negative")) w.robot.radius_m = *x;
    positive("speed", w.robot.speed_m_s);
    positive("arm_speed", w.robot.arm_speed_m_s);
    const yaml::Node& arm = required(n, "arm", "'robot'");
    if (!arm.defined()) return;
    if (!arm.is_map()) return report(arm, "'arm' should be a mapping {reach, poses, roles}");
    keys(arm, {"reach", "poses", "roles"}, "'arm'");
    if (const yaml::Node& v = arm["reach"])
      if (auto x = number(v, "reach"); x && check(v, *x > 0 && *x < 100, "'reach' should be positive (metres)"))
        w.robot.arm.reach_m = *x, reach_given_ = true;
    for (const yaml::Node& p : list(arm["poses"], "poses")) {
      if (!entry(p, "poses")) continue;
      std::string nm = name(required(p, "name", "an arm pose"), "name").value_or("");
      NamedArmPose named{nm, arm_pose(p, nm.empty() ? "pose" : nm, true), at(p)};
      if (!named.name.empty() && unique(w.robot.arm.poses, named.name, "arm pose", p))
        w.robot.arm.poses.push_back(std::move(named));
    }
    const yaml::Node& poses = arm["poses"];
    if (!poses || poses.is_null() || poses.is_sequence()) arm_roles(arm, w.robot.arm);  // else each role would fail too
  }
  // What the simulator and the home graph do at a pose, by role: each role names a pose.
  void arm_roles(const yaml::Node& arm, ArmPoses& a) {
    const yaml::Node& roles = arm["roles"];
    if (roles && !roles.is_map()) return report(roles, "'roles' should map roles (start, person_takes) to poses' names");
    if (roles) keys(roles, {"start", "person_takes"}, "'roles'");
    std::vector<std::string> known;
    for (const NamedArmPose& p : a.poses) known.push_back(p.name);
    auto role = [&](const char* key, std::string& out) {
      const yaml::Node& v = roles[key];  // undefined when there are no roles
      if (!v) return;
      auto nm = name(v, key);
      if (!nm) return;
      if (!a.pose(*nm)) return report(v, "role " + q(key) + " names an unknown pose " + q(*nm) + " (known: " + join(known) + ")");
      out = *nm;
    };
    role("start", a.start);
    role("person_takes", a.person_takes);
    if (!a.poses.empty() && !(roles && roles["start"]))
      report(roles ? roles : arm, "the arm has poses but no role 'start' (roles: {start: POSE}, where the arm starts)");
  }
  void person(const yaml::Node& n, World& w) {
    if (!n.defined()) return;
    if (!n.is_map()) return report(n, "'person' should be a mapping {name, waypoint}");
    keys(n, {"name", "waypoint"}, "'person'");
    w.person.name = text(n["name"], "name").value_or("the person");
    if (auto s = name(required(n, "waypoint", "'person'"), "waypoint"))
      w.person.waypoint = *s, waypoint_refs_.push_back({*s, n["waypoint"]});
  }

  void faults(const std::vector<yaml::Node>& list, World& w) {
    for (const yaml::Node& n : list) {
      if (!n.is_scalar() || n.scalar().empty()) {
        report(n, "each entry of 'faults' is one fault, NAME[=ARG][@SECONDS] as --fault takes it");
        continue;
      }
      w.faults.push_back(FaultText{n.scalar(), at(n)});
    }
  }

  // ---- references between sections ----------------------------------------------------------
  void references(World& w) {
    std::vector<std::string> wps, rms, scs;
    for (const auto& p : w.waypoints) wps.push_back(p.name);
    for (const auto& r : w.rooms) rms.push_back(r.name);
    for (const auto& s : w.scenes) scs.push_back(s.name);
    for (const auto& [nm, n] : waypoint_refs_)
      if (!w.waypoint(nm)) report(n, "unknown waypoint " + q(nm) + " (known: " + join(wps) + ")");
    for (const auto& [nm, n] : room_refs_)
      if (!w.room(nm)) report(n, "unknown room " + q(nm) + " (known: " + join(rms) + ")");
    for (const auto& [nm, n] : door_rooms_)
      if (!w.room(nm)) report(n, "unknown room " + q(nm) + " (known: " + join(rms) + ")");
    if (!w.robot.holding.empty() && !w.item(w.robot.holding)) {
      std::vector<std::string> its;
      for (const auto& it : w.items) its.push_back(it.name);
      report(holds_, "unknown item " + q(w.robot.holding) + " (known: " + join(its) + ")");
    }
    for (std::size_t i = 0; i < w.items.size(); ++i) {
      Item& it = w.items[i];
      const yaml::Node& n = item_nodes_[i];
      bool held = it.name == w.robot.holding;
      if (held && (n["scene"] || n["waypoint"]))
        report(n, "item " + q(it.name) + " is in the robot's clamp ('holds' of 'robot'): give it no 'scene' or 'waypoint'");
      if (!held && !n["scene"] && !n["waypoint"])
        report(n, "an item needs a 'scene' (where it lies) or a 'waypoint', unless the robot 'holds' it");
      if (held && n["at"]) report(n["at"], "item " + q(it.name) + " is in the robot's clamp: it lies nowhere, give it no 'at'");
      if (it.scene.empty()) continue;
      const Scene* s = w.scene(it.scene);
      if (!s) {
        report(n["scene"], "unknown scene " + q(it.scene) + " (known: " + join(scs) + ")");
        continue;
      }
      if (!it.waypoint.empty() && it.waypoint != s->waypoint)
        report(n["waypoint"], "item " + q(it.name) + " lies in scene " + q(s->name) + ", which is worked from " +
                                  q(s->waypoint) + ", not " + q(it.waypoint));
      it.waypoint = s->waypoint;  // objects lying in a scene are grasped from the scene's waypoint
    }
    // A waypoint without a room lies in the room whose area holds it; a scene, in its waypoint's.
    for (auto& p : w.waypoints)
      if (p.room.empty())
        for (const auto& r : w.rooms)
          if (r.area.vertices.size() >= 3 && inside(r.area, p.pose.at)) {
            p.room = r.name;
            break;
          }
    for (auto& s : w.scenes)
      if (s.room.empty())
        if (const Waypoint* p = w.waypoint(s.waypoint)) s.room = p->room;
  }

  // Every arm pose must be one the arm can take: within its reach of the base's centre, on the
  // floor plane (the base cannot bring a pose closer; it can bring an item closer).
  void reach_checks(const World& w) {
    double reach = w.robot.arm.reach_m;
    for (const auto& [xyz, n] : poses_) {
      double d = std::hypot(xyz.x, xyz.y);
      if (d > reach + 1e-9)
        report(n, "the pose lies " + metres(d) + " from the base's centre, beyond the arm's reach of " + metres(reach) +
                      (reach_given_ ? "" : " (the default; set robot.arm.reach)"));
    }
  }
  static std::string metres(double d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", d);
    return buf;
  }
  static std::string point_text(Point2 p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x, p.y);
    return buf;
  }

  // ---- against the map ---------------------------------------------------------------------
  void map_checks(World& w) {
    try {
      w.map = loader_(w.map_file);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics()) report(d.where, d.message);
      return;
    }
    // A handful of points: looked at one by one rather than inflating the whole map.
    std::set<std::string> closed;
    for (const Door& d : w.doors)
      if (!d.open) closed.insert(d.name);
    for (std::size_t i = 0; i < w.waypoints.size(); ++i) {
      const Waypoint& p = w.waypoints[i];
      if (!waypoint_nodes_[i].defined()) continue;  // its pose is already refused
      std::string why = why_blocked(w, p.pose.at, closed);
      if (!why.empty()) report(waypoint_nodes_[i]["pose"], "waypoint " + q(p.name) + " is " + why);
    }
    for (std::size_t i = 0; i < w.items.size(); ++i) {
      const Item& it = w.items[i];
      std::optional<Point2> p = it.at ? item_point(w, it) : std::nullopt;
      if (p && !cell_at(w.map, *p))
        report(item_nodes_[i]["at"], "item " + q(it.name) + " lies at " + point_text(*p) + " of the map frame, outside the map");
    }
    for (const Door& d : w.doors)
      if (d.area.vertices.size() >= 3 && cells_inside(w.map, d.area).empty())
        report(d.where, "door " + q(d.name) + " covers no cell of the map (is it outside the map, or thinner than a cell?)");
  }

  const std::string& file_;
  const MapLoader& loader_;
  YamlReader yaml_;
  std::map<std::string, std::pair<std::string, SourceLocation>> objects_;
  std::map<std::string, Point3> positions_, rotations_;
  std::vector<std::pair<std::string, yaml::Node>> waypoint_refs_, room_refs_, door_rooms_;
  std::vector<yaml::Node> waypoint_nodes_, item_nodes_;
  std::vector<std::pair<Point3, yaml::Node>> poses_;  // each arm pose's xyz, for reach_checks
  yaml::Node holds_;
  bool reach_given_ = false;
};

}  // namespace

bool is_world_name(std::string_view s) {
  if (s.empty() || s.size() > 200 || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  for (char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_')) return false;
  return true;
}

World read_world(std::string_view text, const std::string& file, const MapLoader& map_loader) {
  return WorldReader(text, file, map_loader).read();
}

World load_world(const std::string& path) {
  std::string text = read_file(path);
  return read_world(text, path, [](const std::string& map_path) { return load_occupancy_map(map_path); });
}

}  // namespace midas::world
