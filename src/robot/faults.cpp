#include "robot/faults.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>

namespace midas::robot {
namespace {

struct KindInfo {
  Fault::Kind kind;
  const char* name;
  const char* arg;  // nullptr: takes none
};

constexpr KindInfo kKinds[] = {
    {Fault::Kind::DoorClosed, "door-closed", "DOOR"},      {Fault::Kind::DoorOpened, "door-opened", "DOOR"},
    {Fault::Kind::ArmFails, "arm-fails", nullptr},
    {Fault::Kind::ObjectMissing, "object-missing", "ITEM"}, {Fault::Kind::ObjectMoved, "object-moved", "ITEM:SCENE"},
    {Fault::Kind::Silent, "silent", "COMPONENT"},
    {Fault::Kind::Bumper, "bumper", nullptr},              {Fault::Kind::EmergencyStop, "emergency-stop", nullptr},
    {Fault::Kind::DoorStuck, "door-stuck", "DOOR"},
};

[[noreturn]] void fail(const SourceLocation& where, std::string_view text, const std::string& what) {
  throw InputError(Diagnostic{where, "fault '" + std::string(text) + "': " + what});
}

template <class T>
std::string names_of(const std::vector<T>& v) {
  if (v.empty()) return "none";
  std::string out;
  for (const T& x : v) out += (out.empty() ? "" : ", ") + x.name;
  return out;
}

}  // namespace

std::string_view fault_name(Fault::Kind k) {
  for (const KindInfo& i : kKinds)
    if (i.kind == k) return i.name;
  return "?";
}

std::string fault_usage() {
  std::string out;
  for (const KindInfo& i : kKinds) {
    out += out.empty() ? "" : ", ";
    out += i.name;
    if (i.arg) out += std::string("=") + i.arg;
  }
  return out;
}

Fault parse_fault(std::string_view text, const SourceLocation& where) {
  Fault f;
  f.text = std::string(text);
  std::string_view rest = text;
  if (auto at = rest.rfind('@'); at != std::string_view::npos) {
    std::string time(rest.substr(at + 1));
    rest = rest.substr(0, at);
    char* end = nullptr;
    double s = time.empty() ? -1 : std::strtod(time.c_str(), &end);
    if (time.empty() || end != time.c_str() + time.size() || !std::isfinite(s) || s < 0 || s > 1e9)
      fail(where, text, "'" + time + "' after @ is not a time in seconds (a number, 0 or more)");
    f.at = std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
  }
  std::string_view name = rest;
  bool has_arg = false;
  if (auto eq = rest.find('='); eq != std::string_view::npos) {
    name = rest.substr(0, eq);
    f.arg = std::string(rest.substr(eq + 1));
    has_arg = true;
  }
  const KindInfo* info = nullptr;
  for (const KindInfo& i : kKinds)
    if (name == i.name) info = &i;
  if (!info)
    fail(where, text, name.empty() ? "no fault name (known: " + fault_usage() + ")"
                                   : "unknown fault '" + std::string(name) + "' (known: " + fault_usage() + ")");
  f.kind = info->kind;
  if (info->arg && (!has_arg || f.arg.empty()))
    fail(where, text, std::string(info->name) + " needs an argument: " + info->name + "=" + info->arg);
  if (!info->arg && has_arg) fail(where, text, std::string(info->name) + " takes no argument");
  if (f.kind == Fault::Kind::ObjectMoved) {
    auto colon = f.arg.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == f.arg.size())
      fail(where, text, "object-moved needs an item and a scene: object-moved=ITEM:SCENE");
    f.scene = f.arg.substr(colon + 1);
    f.arg.resize(colon);
  }
  return f;
}

void check_fault(const Fault& f, const world::World& w, const SourceLocation& where, const RobotDescription* robot) {
  auto known = [](const auto& v, const std::string& name) {
    for (const auto& x : v)
      if (x.name == name) return true;
    return false;
  };
  switch (f.kind) {
    case Fault::Kind::DoorClosed:
    case Fault::Kind::DoorOpened:
    case Fault::Kind::DoorStuck:
      if (!known(w.doors, f.arg)) fail(where, f.text, "unknown door '" + f.arg + "' (known: " + names_of(w.doors) + ")");
      break;
    case Fault::Kind::ObjectMoved:
      if (!known(w.scenes, f.scene))
        fail(where, f.text, "unknown scene '" + f.scene + "' (known: " + names_of(w.scenes) + ")");
      [[fallthrough]];
    case Fault::Kind::ObjectMissing:
      if (!known(w.items, f.arg)) fail(where, f.text, "unknown item '" + f.arg + "' (known: " + names_of(w.items) + ")");
      break;
    case Fault::Kind::Silent:
      if (robot && !robot->component(f.arg)) {
        std::string all;
        for (const ComponentSpec& c : robot->components) all += (all.empty() ? "" : ", ") + c.name;
        fail(where, f.text, "unknown component '" + f.arg + "' (known: " + (all.empty() ? "none" : all) + ")");
      }
      break;
    case Fault::Kind::ArmFails:
    case Fault::Kind::Bumper: {
      const char* kind = f.kind == Fault::Kind::ArmFails ? "arm" : "base";
      bool has = !robot;
      if (robot)
        for (const ComponentSpec& c : robot->components) has = has || c.simulation == kind;
      if (!has) fail(where, f.text, "the robot " + robot->name + " has no " + kind);
      break;
    }
    default: break;
  }
}

std::vector<Fault> parse_faults(const std::vector<world::FaultText>& listed, const world::World& world,
                                const RobotDescription* robot) {
  std::vector<Fault> out;
  std::vector<Diagnostic> problems;
  for (const world::FaultText& t : listed) {
    try {
      Fault f = parse_fault(t.text, t.where);
      check_fault(f, world, t.where, robot);
      out.push_back(std::move(f));
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  return out;
}

std::vector<Fault> parse_faults(const std::vector<std::string>& texts, const world::World& world,
                                const SourceLocation& where, const RobotDescription* robot) {
  std::vector<world::FaultText> listed;
  for (const std::string& t : texts) listed.push_back({t, where});
  return parse_faults(listed, world, robot);
}

std::vector<Fault> run_faults(const world::World& world, const std::vector<std::string>& command_line,
                              const RobotDescription* robot) {
  std::vector<world::FaultText> listed = world.faults;
  for (const std::string& t : command_line) listed.push_back({t, {"--fault", 0, 0}});
  return parse_faults(listed, world, robot);
}

}  // namespace midas::robot
