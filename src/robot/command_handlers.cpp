#include "robot/command_handlers.hpp"

#include <memory>

namespace midas::robot {
namespace {

exec::ValueType value_type(const ArgType& t) {
  switch (t.kind) {
    case ArgType::Kind::Integer: return exec::ValueType::Integer;
    case ArgType::Kind::Boolean: return exec::ValueType::Boolean;
    default: return exec::ValueType::String;
  }
}

std::vector<std::string> allowed_words(const ArgType& t, const ObjectsByType& objects) {
  if (t.kind == ArgType::Kind::Word) return t.one_of;
  if (t.kind != ArgType::Kind::Object) return {};
  auto it = objects.find(t.pddl_type);
  return it == objects.end() ? std::vector<std::string>{} : it->second;
}

std::string answers_text(const CommandSpec& c) {
  if (c.stop) return " (at once, no event)";
  std::string out;
  for (const std::string& a : c.answers) out += (out.empty() ? " -> " : " | ") + a;
  return out;
}

// A latch's value: the robot's events read since the last call, the last of set_by / reset_by wins.
struct Latch {
  const LatchSpec* spec;
  std::size_t seen = 0;
  bool value = false;
  bool read(const CommandPort& robot) {
    const auto& events = robot.events();
    for (; seen < events.size(); ++seen) {
      const std::string& name = events[seen].event.name;
      if (name == spec->set_by) value = true;
      else if (!spec->reset_by.empty() && name == spec->reset_by) value = false;
    }
    return value;
  }
};

}  // namespace

Fields command_fields(const CommandSpec& command, const exec::CallContext& call) {
  Fields fields;
  for (std::size_t i = 0; i < command.args.size() && i < call.arg_count(); ++i) {
    const CommandArg& a = command.args[i];
    switch (a.type.kind) {
      case ArgType::Kind::Integer: fields.emplace(a.field, call.integer(i)); break;
      case ArgType::Kind::Boolean: fields.emplace(a.field, call.boolean(i)); break;
      default: fields.emplace(a.field, call.string(i)); break;
    }
  }
  return fields;
}

void register_command_handlers(exec::HandlerRegistry& registry, const RobotDescription& description, CommandPort& robot,
                               const ObjectsByType& objects) {
  for (const ComponentSpec& component : description.components) {
    for (const CommandSpec& command : component.commands) {
      if (command.handler.empty()) continue;  // sent by the run itself
      exec::HandlerSpec spec;
      spec.name = command.handler;
      for (const CommandArg& a : command.args)
        spec.params.push_back({a.param, exec::TypeSpec::of(value_type(a.type)), std::nullopt, allowed_words(a.type, objects)});
      spec.summary = (command.summary.empty() ? component.name + "." + command.verb : command.summary) + answers_text(command);
      spec.fn = [&robot, &command, name = component.name](exec::CallContext& call) {
        try {
          robot.send(name, command.verb, command_fields(command, call));
        } catch (const CommandError& e) {
          throw exec::HandlerError(e.what());
        }
      };
      registry.add(std::move(spec));
    }
    for (const LatchSpec& latch : component.latches) {
      exec::HandlerSpec spec;
      spec.name = latch.handler;
      spec.result = exec::TypeSpec::of(exec::ValueType::Boolean);
      spec.summary = "condition: " + (latch.summary.empty() ? "true after " + latch.set_by : latch.summary);
      auto state = std::make_shared<Latch>(Latch{&latch});
      spec.fn = [&robot, state](exec::CallContext& call) { call.set_result(state->read(robot)); };
      registry.add(std::move(spec));
    }
  }
}

}  // namespace midas::robot
