#pragma once
// SAM's dynamic facts (examples/sam/domain.pddl) read off a simulated world, for tests that check
// where things ended up in SAM's own words: (mobile-base ?pt ?a), (arm-pose ?pt ?r),
// (clamp-open)/(not-clamp-open), (clamp-holds ?o)/(clamp-empty), (position ?o ?pt), (in-scene ?o ?s),
// (person-holds ?o), from the robot's state as plain data (what any robot reports) or from the
// simulation. The robot itself knows no domain: this is the tests' reading of it.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "robot/sim_world.hpp"

namespace midas::testing {

// The facts that hold now, sorted. A missing item has no position; between poses, no arm-pose.
// `heading`: the world file's (SAM's is abm).
inline std::vector<std::string> sam_facts(const robot::RobotState& w, const std::string& heading = "abm") {
  std::vector<std::string> facts;
  const std::string& at = w.nearest_waypoint;
  if (!at.empty()) facts.push_back("(mobile-base " + at + " " + heading + ")");
  if (!w.arm_position.empty()) facts.push_back("(arm-pose " + w.arm_position + " " + w.arm_rotation + ")");
  facts.push_back(w.gripper_open ? "(clamp-open)" : "(not-clamp-open)");
  facts.push_back(w.held.empty() ? "(clamp-empty)" : "(clamp-holds " + w.held + ")");
  for (const auto& [name, s] : w.items) {
    if (s.missing) continue;
    switch (s.place) {
      case robot::ItemPlace::Scene:
        facts.push_back("(in-scene " + name + " " + s.scene + ")");
        facts.push_back("(position " + name + " " + s.waypoint + ")");
        break;
      case robot::ItemPlace::Waypoint: facts.push_back("(position " + name + " " + s.waypoint + ")"); break;
      case robot::ItemPlace::Held: break;  // clamp-holds, above
      case robot::ItemPlace::Person: facts.push_back("(person-holds " + name + ")"); break;
    }
  }
  std::sort(facts.begin(), facts.end());
  return facts;
}

inline std::vector<std::string> sam_facts(const robot::SimWorld& w) { return sam_facts(w.state(), w.world().robot.heading); }

// A fact as compared: lower case, single spaces, no parentheses.
inline std::string normal_fact(std::string_view text) {
  std::string out;
  bool space = false;
  for (char ch : text) {
    if (ch == '(' || ch == ')' || std::isspace(static_cast<unsigned char>(ch))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return out;
}

// Whether a ground fact holds, written as in PDDL: "(position migralgine pt5)".
inline bool holds(const robot::RobotState& w, std::string_view fact) {
  std::string want = normal_fact(fact);
  for (const std::string& f : sam_facts(w))
    if (normal_fact(f) == want) return true;
  return false;
}
inline bool holds(const robot::SimWorld& w, std::string_view fact) { return holds(w.state(), fact); }

}  // namespace midas::testing
