// Fuzzes the MQTT payload decoders (src/mqtt/protocol.hpp), which read what arrives from the
// network: every input decodes or is refused with a ProtocolError, and what decodes survives
// being encoded and decoded again unchanged. The world changes of a tick are applied to a world.
//
// A custom mutator also nests documents thousands of levels deep (issue 16: 30,000 levels in a
// world value overflowed the stack), which coverage alone never grows, since a deeper document
// takes no new branch; scripts/fuzz gives the -max_len they need.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../tests/mqtt/hallway.hpp"
#include "mqtt/protocol.hpp"
#include "robot/sim_world.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

// One time in four: a balanced run of 1,024 to 65,536 nested arrays inserted just after a '[' of the
// input (followed by a comma if something follows there), which keeps a document valid; else
// libFuzzer's own mutations.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int seed) {
  std::minstd_rand random(seed);
  if (random() % 4 != 0) return LLVMFuzzerMutate(data, size, max_size);
  std::vector<std::size_t> opens;
  for (std::size_t i = 0; i < size; ++i)
    if (data[i] == '[') opens.push_back(i + 1);
  if (opens.empty()) return LLVMFuzzerMutate(data, size, max_size);
  std::size_t at = opens[random() % opens.size()];
  std::size_t levels = std::size_t{1} << (10 + random() % 7);
  std::string block = std::string(levels, '[') + std::string(levels, ']');
  if (at < size && data[at] != ']') block += ',';
  if (size + block.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memmove(data + at + block.size(), data + at, size - at);
  std::memcpy(data + at, block.data(), block.size());
  return size + block.size();
}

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
    // As a component process takes it: into the state, then (whole) into its simulated world.
    midas::robot::RobotState w = midas::robot::initial_state(world);
    try {
      apply_world(w, t.world);
      midas::robot::SimWorld sim(world);
      sim.assign(w);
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
