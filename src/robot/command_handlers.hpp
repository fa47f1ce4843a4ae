#pragma once
// The handlers a robot description gives the scenarios: each command's handler sends that
// command to its component through the robot (CommandPort) and returns at once; each latch is a
// condition that is true from one event of the robot until another. Word arguments of a PDDL
// type are checked at load time against that type's objects, so that a plan for another home is
// refused before anything moves.
//
//   auto handlers = midas::exec::HandlerRegistry::with_builtins();
//   midas::robot::register_command_handlers(handlers, description, robot, objects_by_type(domain, problem));
#include <map>
#include <string>
#include <vector>

#include "exec/registry.hpp"
#include "robot/command_port.hpp"
#include "robot/description.hpp"

namespace midas::robot {

// The objects a command argument of each PDDL type may name (a type's objects include those of
// its subtypes). A type absent from the map, or with no objects, accepts any word.
using ObjectsByType = std::map<std::string, std::vector<std::string>, std::less<>>;

// Throws std::invalid_argument when a handler of the description is already registered (a
// built-in of the same name).
void register_command_handlers(exec::HandlerRegistry& registry, const RobotDescription& description, CommandPort& robot,
                               const ObjectsByType& objects = {});

// The command's fields from a handler call's arguments, in the description's names and types.
Fields command_fields(const CommandSpec& command, const exec::CallContext& call);

}  // namespace midas::robot
