// Fuzzes the simulated robot with any sequence of commands, clock advances, door changes and
// faults: nothing crashes, a malformed command is refused with a CommandError, and the ground
// truth stays consistent (an item is held exactly when the gripper says so, and lies somewhere on
// the map exactly when it is in a scene or at a waypoint; every command gets at most one answer).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "../tests/robot/corridor.hpp"
#include "robot/faults.hpp"
#include "robot/sim_robot.hpp"

namespace {

using namespace midas;
using robot::Command;
using robot::Fields;

struct Input {
  const std::uint8_t* p;
  std::size_t n;
  std::uint8_t next() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[next() % v.size()]; }
};

const std::vector<std::string> kWords = {"pt1", "pt2", "pt3", "pt4", "pt5", "pt9", "abm", "north", "ptr1", "ptr2",
                                         "ptr3", "ptrt", "ptrd", "ptrh", "rotr1", "rotr2", "rotr3", "rotrt", "rotrd",
                                         "rotrh", "table", "migralgine", "SOPEN_GRIPPER_FULL", "SCLOSE_GRIPPER_FULL",
                                         "SCLOSE_GRIPPER_ON_OBJECT", ""};
const std::vector<std::string> kComponents = {"base", "arm", "gripper", "camera", "display", "wheel"};
const std::vector<std::string> kVerbs = {"move_to", "approach", "stop", "move", "move_until_barrier", "open",
                                         "close", "recognize", "show", "fly"};
const std::vector<std::string> kArgs = {"target", "heading", "position", "rotation", "object", "max_distance_mm",
                                        "action", "scene", "text", "type"};
const std::vector<std::string> kFaults = {"door-closed=hall", "door-opened=hall", "arm-fails",
                                          "object-missing=migralgine", "silent=base", "silent=arm",
                                          "silent=gripper", "silent=camera", "bumper", "emergency-stop"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const world::World world = robot::testing::corridor();
  static const world::RoutePlanner planner(world);
  robot::SimRobot sim(midas::testing::sam_robot(), world, planner);
  std::map<std::uint64_t, int> answers;
  sim.connect([&](const robot::Event& e) {
    if (e.request_id && ++answers[e.request_id] > 1) std::abort();
  });
  Input in{data, size};
  robot::Duration now{0};
  while (in.n > 0) {
    switch (in.next() % 5) {
      case 0:
      case 1: {
        Command c;
        c.component = in.pick(kComponents);
        c.verb = in.pick(kVerbs);
        int args = in.next() % 4;
        for (int i = 0; i < args; ++i) {
          const std::string& name = in.pick(kArgs);
          std::uint8_t kind = in.next() % 4;
          if (kind == 0) c.args[name] = static_cast<std::int64_t>(static_cast<std::int8_t>(in.next())) * 10;
          else if (kind == 1) c.args[name] = in.next() % 2 == 0;
          else c.args[name] = in.pick(kWords);
        }
        try {
          sim.send(c);
        } catch (const robot::CommandError&) {
        }
        break;
      }
      case 2: {  // up to 25.5 s
        int ticks = in.next() * 10;
        for (int i = 0; i < ticks; ++i) {
          now += std::chrono::milliseconds(10);
          sim.advance(now);
        }
        break;
      }
      case 3: sim.world().set_door("hall", in.next() % 2 == 0); break;
      case 4: {
        robot::Fault f = robot::parse_fault(in.pick(kFaults), {"fuzz", 0, 0});
        f.at = now + std::chrono::milliseconds(10 * in.next());
        sim.add_fault(f);
        break;
      }
    }
    const robot::SimWorld& w = sim.world();
    for (const auto& [name, item] : w.items()) {
      bool held = item.place == robot::ItemPlace::Held;
      if (held != (w.held == name)) std::abort();
      bool lies = item.place == robot::ItemPlace::Scene || item.place == robot::ItemPlace::Waypoint;
      if (lies != item.at.has_value()) std::abort();
    }
    if (!w.held.empty() && w.gripper_open) std::abort();
  }
  return 0;
}
