#pragma once
// Names to indices for the large tables of a scenario (100,000 states): an open-addressing table,
// several times faster to build than a node-based map, which costs one allocation per name.
// Shared by the model checks (check.cpp) and the executor's compiler (src/exec/compile.cpp).
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace midas::scenario {

class NameIndex {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  // Empties the table and sizes it for `count` names. The names are viewed, not copied: they must
  // outlive the table's use.
  void reset(std::size_t count) {
    std::size_t capacity = 16;
    while (capacity < count * 2) capacity *= 2;
    slots_.assign(capacity, Slot{});
    names_.clear();
    names_.reserve(count);
    mask_ = capacity - 1;
  }
  // Adds `name` with `id`; when the name is there already, leaves the table as is and returns the
  // id it had.
  std::uint32_t add(std::string_view name, std::uint32_t id) {
    if (names_.size() * 2 >= slots_.size()) grow();
    std::uint64_t h = hash(name);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (slot.entry == kNone) {
        slot = {h, static_cast<std::uint32_t>(names_.size())};
        names_.push_back({name, id});
        return kNone;
      }
      if (slot.hash == h && names_[slot.entry].first == name) return names_[slot.entry].second;
    }
  }
  // The id of `name`, or kNone.
  std::uint32_t find(std::string_view name) const {
    if (slots_.empty()) return kNone;
    std::uint64_t h = hash(name);
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (slot.entry == kNone) return kNone;
      if (slot.hash == h && names_[slot.entry].first == name) return names_[slot.entry].second;
    }
  }

 private:
  static std::uint64_t hash(std::string_view s) { return std::hash<std::string_view>{}(s); }
  // More names than reset() was told of: twice the slots, every name placed again.
  void grow() {
    auto names = std::move(names_);
    reset(names.size() * 2 + 8);
    for (const auto& [name, id] : names) add(name, id);
  }
  struct Slot {
    std::uint64_t hash = 0;
    std::uint32_t entry = kNone;  // into names_
  };
  std::vector<Slot> slots_;
  std::vector<std::pair<std::string_view, std::uint32_t>> names_;
  std::size_t mask_ = 0;
};

}  // namespace midas::scenario
