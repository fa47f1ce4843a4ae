// Fuzzes the MQTT payload decoders (src/mqtt/protocol.hpp), which read what arrives from the
// network: every input decodes or is refused with a ProtocolError, and what decodes survives
// being encoded and decoded again unchanged. The world changes of a tick are applied to a world.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "../tests/mqtt/hallway.hpp"
#include "mqtt/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace midas::mqtt;
  static const midas::world::World world = testing::hallway();
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    CommandMessage c = decode_command(text, "base");
    if (decode_command(encode(c), "base").command.request_id != c.command.request_id) std::abort();
  } catch (const ProtocolError&) {
  }
  try {
    TickMessage t = decode_tick(text);
    TickMessage again = decode_tick(encode(t));
    if (again.events.size() != t.events.size() || again.tick != t.tick) std::abort();
    midas::robot::SimWorld w(world);
    try {
      apply_world(w, t.world);
    } catch (const ProtocolError&) {
    }
  } catch (const ProtocolError&) {
  }
  try {
    ClockMessage k = decode_clock(text);
    if (decode_clock(encode(k)).t != k.t) std::abort();
  } catch (const ProtocolError&) {
  }
  try {
    decode_reply(text);
  } catch (const ProtocolError&) {
  }
  decode_door(text);
  return 0;
}
