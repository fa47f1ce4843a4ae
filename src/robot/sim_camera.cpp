// The simulated arm cameras and the person's display.
#include <chrono>

#include "robot/sim_components.hpp"

namespace midas::robot {

SimCamera::SimCamera(SimWorld& world, const SimTimings& timings, EventSink sink)
    : Component("camera", std::move(sink)), world_(world), timings_(timings) {}

void SimCamera::on_command(const Command& c) {
  if (c.verb != "recognize") throw CommandError("camera: unknown verb '" + c.verb + "' (known: recognize)");
  Look l;
  l.request = c.request_id;
  l.scene = string_arg(c, "scene");
  l.object = string_arg(c, "object");
  if (look_)
    answer_later({"Camera_ObjectNotFound",
                  {{"reason", "camera busy with command #" + std::to_string(look_->request)}, {"object", l.object}},
                  l.request});
  else
    look_ = std::move(l);
}

void SimCamera::on_advance(Duration now) {
  if (!look_) return;
  Look& l = *look_;
  if (!l.started) {
    l.started = true;
    l.start = now;
  }
  if (now - l.start < std::chrono::duration_cast<Duration>(std::chrono::duration<double>(timings_.camera_recognition_s)))
    return;
  // What the image shows, at the end of the recognition.
  std::optional<std::string> miss;
  const world::Scene* scene = world_.scene(l.scene);
  const ItemState* item = world_.item(l.object);
  if (!scene) {
    miss = "unknown scene " + l.scene;
  } else if (!item) {
    miss = "unknown item " + l.object;
  } else if (scene->waypoint != world_.robot_waypoint) {
    miss = "the " + l.scene + " is not in view (its place is " + scene->waypoint + ", the base is " +
           (world_.robot_waypoint.empty() ? std::string("between waypoints") : "at " + world_.robot_waypoint) + ")";
  } else if (item->place != ItemPlace::Scene || item->scene != l.scene) {
    miss = "the " + l.object + " is not in the " + l.scene + " (it is " + world_.where(l.object) + ")";
  } else if (item->missing) {
    miss = "the " + l.object + " is not in the " + l.scene;
  }
  Event e = miss ? Event{"Camera_ObjectNotFound", {{"reason", *miss}, {"object", l.object}}, l.request}
                 : Event{"Camera_ObjectRecognized", {{"object", l.object}, {"scene", l.scene}}, l.request};
  look_.reset();
  emit(std::move(e));
}

void SimDisplay::on_command(const Command& c) {
  if (c.verb != "show") throw CommandError("display: unknown verb '" + c.verb + "' (known: show)");
  auto type = c.args.find("type");
  lines_.push_back({now_, type == c.args.end() ? std::string("INFO") : field_text(type->second), string_arg(c, "text")});
}

}  // namespace midas::robot
