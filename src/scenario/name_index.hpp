#pragma once
// Names to indices for the large tables of a scenario (100,000 states): an open-addressing table,
// several times faster to build than a node-based map, which costs one allocation per name.
// Shared by the model checks (check.cpp) and the executor's compiler (src/exec/compile.cpp).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "common/huge_pages.hpp"

namespace midas::scenario {

class NameIndex {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  // Empties the table and sizes it for `count` names. The names are viewed, not copied: they must
  // outlive the table's use.
  void reset(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity < count * 2) capacity *= 2;
    slots_.clear();
    slots_.reserve(capacity);
    advise_huge_pages(slots_);
    slots_.assign(capacity, Slot{});
    names_.clear();
    names_.reserve(count);
    advise_huge_pages(names_);
    mask_ = capacity - 1;
  }
  // Adds `name` with `id`; when the name is there already, leaves the table as is and returns the
  // id it had.
  std::uint32_t add(std::string_view name, std::uint32_t id) {
    if (names_.size() * 2 >= slots_.size()) grow();
    std::uint64_t h = hash(name);
    auto tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.entry == kNone) {
        slot = {tag, static_cast<std::uint32_t>(names_.size())};
        names_.push_back({name, id});
        return kNone;
      }
      if (slot.tag == tag && names_[slot.entry].first == name) return names_[slot.entry].second;
    }
  }
  // The id of `name`, or kNone.
  std::uint32_t find(std::string_view name) const {
    if (slots_.empty()) return kNone;
    std::uint64_t h = hash(name);
    auto tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (slot.entry == kNone) return kNone;
      if (slot.tag == tag && names_[slot.entry].first == name) return names_[slot.entry].second;
    }
  }
  // Asks the processor to fetch the slot where `name` goes: a table of 100,000 names is larger
  // than the cache, so that adding names in a loop waits on memory at every one unless the slot
  // of a name a few places ahead is fetched meanwhile.
  static constexpr std::size_t kPrefetchAhead = 8;
  void prefetch(std::string_view name) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[hash(name) & mask_]);
  }

 private:
  // Eight bytes at a time, inline: std::hash's out-of-line byte hash was a tenth of the table's cost.
  static std::uint64_t hash(std::string_view s) {
    std::uint64_t h = 0x9E3779B97F4A7C15ull ^ s.size();
    std::size_t i = 0;
    for (; i + 8 <= s.size(); i += 8) h = mix(h ^ word(s.data() + i, 8));
    return mix(h ^ word(s.data() + i, s.size() - i));
  }
  static std::uint64_t word(const char* p, std::size_t n) {
    std::uint64_t w = 0;
    if (n > 0) std::memcpy(&w, p, n);
    return w;
  }
  static std::uint64_t mix(std::uint64_t h) {  // MurmurHash3's finaliser
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDull;
    h ^= h >> 33;
    h *= 0xC4CEB9FE1A85EC53ull;
    return h ^ (h >> 33);
  }
  // More names than reset() was told of: twice the slots, every name placed again.
  void grow() {
    auto names = std::move(names_);
    reset(names.size() * 2 + 8);
    for (const auto& [name, id] : names) add(name, id);
  }
  struct Slot {
    std::uint32_t tag = 0;       // the hash's high half: most mismatches are told without the name
    std::uint32_t entry = kNone;  // into names_
  };
  std::vector<Slot> slots_;
  std::vector<std::pair<std::string_view, std::uint32_t>> names_;
  std::size_t mask_ = 0;
};

}  // namespace midas::scenario
