#pragma once
// The waypoints' routes kept between runs. They depend only on the home's geometry (the map, the
// robot's radius and speed, the doors, the forbidden zones, the waypoints), which rarely changes,
// yet planning them is most of what a run does before the robot first moves (36 grid searches in
// SAM's flat). A file per geometry, named by a fingerprint of all of it, holds them; a file that
// is missing, unreadable or does not match is planned anew and rewritten.
//
//   RouteCache cache = RouteCache::from_environment();   // MIDAS_ROUTE_CACHE, else ~/.cache/midas
//   Connectivity c = cache.connect(world, planner, {});   // as connect_waypoints(world, planner, {})
#include <cstdint>
#include <optional>
#include <set>
#include <string>

#include "world/connectivity.hpp"

namespace midas::world {

// A fingerprint of everything connect_waypoints' answer depends on, with these doors closed.
std::uint64_t route_fingerprint(const World& world, const std::set<std::string>& closed_doors);

class RouteCache {
 public:
  // No directory: nothing kept, every call plans.
  RouteCache() = default;
  explicit RouteCache(std::string directory) : dir_(std::move(directory)) {}
  // MIDAS_ROUTE_CACHE names the directory ("off" keeps nothing); without it,
  // $XDG_CACHE_HOME/midas, else $HOME/.cache/midas; none when neither is set.
  static RouteCache from_environment();

  const std::string& directory() const { return dir_; }

  // connect_waypoints(world, planner, closed_doors), read from the directory when a file there
  // matches this geometry, else planned and written there (atomically: a file appears whole or
  // not at all). A directory that cannot be written only costs the planning.
  Connectivity connect(const World& world, const RoutePlanner& planner, const std::set<std::string>& closed_doors) const;

  // The file for a fingerprint, and reading and writing it (for tests and `connect`).
  std::string file_for(std::uint64_t fingerprint) const;
  std::optional<Connectivity> read(std::uint64_t fingerprint, const World& world) const;
  bool write(std::uint64_t fingerprint, const Connectivity& c) const;

 private:
  std::string dir_;
};

}  // namespace midas::world
