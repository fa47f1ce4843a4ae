// Built when the robot stage is absent: the mission then has no simulated world to show.
#include "server/live_mission.hpp"

namespace midas::server {
void LiveMission::world_changed(const robot::SimWorld&, supervisor::Duration) {}
}  // namespace midas::server
