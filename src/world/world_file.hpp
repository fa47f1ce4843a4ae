#pragma once
// Reading a world file (YAML, format in docs/world.md): the map it names, the robot, the person,
// rooms, doors, forbidden zones, waypoints, scenes and items. Every problem found is reported
// with file:line:col and the field it concerns, several at once where they are independent.
#include <functional>
#include <string>
#include <string_view>

#include "world/world_model.hpp"

namespace midas::world {

// Loads the world file and the map it names (relative to the world file's directory).
// Throws InputError.
World load_world(const std::string& path);

// The same from text: `map_loader` is given the resolved map path (tests and the fuzz target
// hand back a grid of their own). Throws InputError.
using MapLoader = std::function<OccupancyGrid(const std::string& map_path)>;
World read_world(std::string_view text, const std::string& file, const MapLoader& map_loader);

// Whether `name` can be a PDDL object of the world: a lowercase letter, then lowercase letters,
// digits, '-' or '_'.
bool is_world_name(std::string_view name);

}  // namespace midas::world
