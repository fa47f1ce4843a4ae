#include "world/route_cache.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace midas::world {
namespace {

// Bump when the route planner or connect_waypoints changes what they answer for the same
// geometry: every file written before then stops matching.
constexpr int kVersion = 1;
constexpr std::uintmax_t kLargestFile = 64u << 20;  // far above any flat's routes

// FNV-1a over the geometry's bytes.
class Fingerprint {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  void number(double v) { bytes(&v, sizeof v); }
  void count(std::size_t n) {
    std::uint64_t v = n;
    bytes(&v, sizeof v);
  }
  void text(const std::string& s) {
    count(s.size());  // so that "ab" + "c" is not "a" + "bc"
    bytes(s.data(), s.size());
  }
  void point(Point2 p) { number(p.x), number(p.y); }
  void polygon(const Polygon& a) {
    count(a.vertices.size());
    for (Point2 v : a.vertices) point(v);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

// The fingerprint as the file names and holds it: 16 hexadecimal digits.
std::string hex(std::uint64_t fingerprint) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(fingerprint));
  return out;
}

using nlohmann::json;

json points_json(const std::vector<Point2>& line) {
  json out = json::array();
  for (Point2 p : line) out.push_back({p.x, p.y});
  return out;
}

bool finite(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

// The file's connectivity, or nullopt when any part is not what connect_waypoints writes for
// this world's waypoints and doors.
std::optional<Connectivity> from_json(const json& j, const World& world) {
  auto waypoint = [&](const json& v) { return v.is_string() && world.waypoint(v.get<std::string>()) != nullptr; };
  auto door = [&](const json& v) { return v.is_string() && world.door(v.get<std::string>()) != nullptr; };
  auto names = [&](const json& v, std::size_t least, auto&& ok_at) {
    if (!v.is_array() || v.size() < least) return false;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!ok_at(i, v[i])) return false;
    return true;
  };
  Connectivity c;
  if (!j.is_object() || !j.contains("paths") || !j["paths"].is_array()) return std::nullopt;
  for (const json& p : j["paths"]) {
    if (!p.is_object() || !waypoint(p.value("from", json())) || !waypoint(p.value("to", json())) ||
        !finite(p.value("length_m", json())) || !p.value("drive_time_s", json()).is_number_integer())
      return std::nullopt;
    Connection k;
    k.from = p["from"].get<std::string>();
    k.to = p["to"].get<std::string>();
    k.length_m = p["length_m"].get<double>();
    k.drive_time_s = p["drive_time_s"].get<int>();
    if (k.drive_time_s < 1 || k.length_m < 0) return std::nullopt;
    const json& route = p.value("route", json());
    if (!route.is_array() || route.empty()) return std::nullopt;
    for (const json& pt : route) {
      if (!pt.is_array() || pt.size() != 2 || !finite(pt[0]) || !finite(pt[1])) return std::nullopt;
      k.route.push_back({pt[0].get<double>(), pt[1].get<double>()});
    }
    const json& doors = p.value("doors", json());
    if (!names(doors, 0, [&](std::size_t, const json& d) { return door(d); })) return std::nullopt;
    for (const json& d : doors) k.doors.push_back(d.get<std::string>());
    c.paths.push_back(std::move(k));
  }
  auto lists = [&](const char* key, std::size_t least, auto&& ok_at, auto&& add) {
    const json& v = j.value(key, json::array());
    if (!v.is_array()) return false;
    for (const json& entry : v) {
      if (!names(entry, least, ok_at)) return false;
      add(entry);
    }
    return true;
  };
  auto strings = [](const json& e) {
    std::vector<std::string> out;
    for (const json& s : e) out.push_back(s.get<std::string>());
    return out;
  };
  bool ok =
      lists("via", 3, [&](std::size_t, const json& v) { return waypoint(v); },
            [&](const json& e) { c.via.push_back(strings(e)); }) &&
      lists("unreachable", 2, [&](std::size_t, const json& v) { return waypoint(v); },
            [&](const json& e) { c.unreachable.emplace_back(e[0].get<std::string>(), e[1].get<std::string>()); }) &&
      lists("many_doors", 4, [&](std::size_t i, const json& v) { return i < 2 ? waypoint(v) : door(v); },
            [&](const json& e) { c.many_doors.push_back(strings(e)); });
  if (!ok) return std::nullopt;
  return c;
}

json to_json(std::uint64_t fingerprint, const Connectivity& c) {
  json paths = json::array();
  for (const Connection& k : c.paths)
    paths.push_back({{"from", k.from}, {"to", k.to}, {"length_m", k.length_m}, {"drive_time_s", k.drive_time_s},
                     {"route", points_json(k.route)}, {"doors", k.doors}});
  json unreachable = json::array();
  for (const auto& [a, b] : c.unreachable) unreachable.push_back({a, b});
  return {{"midas_routes", kVersion}, {"fingerprint", hex(fingerprint)},       {"paths", paths},
          {"via", c.via},             {"unreachable", unreachable}, {"many_doors", c.many_doors}};
}

}  // namespace

std::uint64_t route_fingerprint(const World& w, const std::set<std::string>& closed) {
  Fingerprint f;
  f.count(kVersion);
  const OccupancyGrid& m = w.map;
  f.count(static_cast<std::size_t>(m.width)), f.count(static_cast<std::size_t>(m.height));
  f.number(m.resolution_m), f.point(m.origin.at), f.number(m.origin.theta);
  f.count(m.occupied.size());
  f.bytes(m.occupied.data(), m.occupied.size());
  f.number(w.robot.radius_m), f.number(w.robot.speed_m_s), f.number(w.via_radius_m);
  f.count(w.doors.size());
  for (const Door& d : w.doors) f.text(d.name), f.polygon(d.area);
  f.count(w.forbidden.size());
  for (const ForbiddenZone& z : w.forbidden) f.text(z.name), f.polygon(z.area);
  f.count(w.waypoints.size());
  for (const Waypoint& p : w.waypoints) f.text(p.name), f.point(p.pose.at);
  f.count(closed.size());
  for (const std::string& d : closed) f.text(d);
  return f.value();
}

RouteCache RouteCache::from_environment() {
  if (const char* dir = std::getenv("MIDAS_ROUTE_CACHE"); dir && *dir)
    return std::strcmp(dir, "off") == 0 ? RouteCache() : RouteCache(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return RouteCache(std::string(xdg) + "/midas");
  if (const char* home = std::getenv("HOME"); home && *home) return RouteCache(std::string(home) + "/.cache/midas");
  return RouteCache();
}

std::string RouteCache::file_for(std::uint64_t fingerprint) const {
  return dir_ + "/routes-" + hex(fingerprint) + ".json";
}

std::optional<Connectivity> RouteCache::read(std::uint64_t fingerprint, const World& world) const {
  if (dir_.empty()) return std::nullopt;
  const std::string path = file_for(fingerprint);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) > kLargestFile || ec)
    return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  json j = json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("midas_routes", json()) != kVersion || j.value("fingerprint", json()) != hex(fingerprint))
    return std::nullopt;
  return from_json(j, world);
}

bool RouteCache::write(std::uint64_t fingerprint, const Connectivity& c) const {
  if (dir_.empty()) return false;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  const std::string path = file_for(fingerprint);
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << to_json(fingerprint, c).dump();
    if (!out.flush()) {
      std::filesystem::remove(temp, ec);
      return false;
    }
  }
  // A reader sees the old file or the new one, never half of one.
  std::filesystem::rename(temp, path, ec);
  if (!ec) return true;
  std::filesystem::remove(temp, ec);
  return false;
}

Connectivity RouteCache::connect(const World& world, const RoutePlanner& planner,
                                 const std::set<std::string>& closed_doors) const {
  const std::uint64_t key = route_fingerprint(world, closed_doors);
  if (std::optional<Connectivity> kept = read(key, world)) return std::move(*kept);
  Connectivity c = connect_waypoints(world, planner, closed_doors);
  write(key, c);
  return c;
}

}  // namespace midas::world
