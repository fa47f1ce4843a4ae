#pragma once
// Small helpers of the MQTT tests: what an action threw, and waiting for a condition that the
// network threads make true.
#include <chrono>
#include <exception>
#include <functional>
#include <string>
#include <thread>

namespace midas::mqtt::testing {

// The message of what `f` threw, or "(no exception)".
inline std::string text_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// Whether `pred` became true within 10 s.
inline bool eventually(const std::function<bool()>& pred) {
  for (int i = 0; i < 1000 && !pred(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return pred();
}

}  // namespace midas::mqtt::testing
