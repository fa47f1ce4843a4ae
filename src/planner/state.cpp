#include "planner/state.hpp"

namespace midas::planner {

StateRegistry::StateRegistry(int num_facts)
    : words_(num_facts == 0 ? 1 : (num_facts + 63) / 64), table_(1024, -1), mask_(1023) {}

std::uint64_t StateRegistry::hash(const Word* s) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < words_; ++i) {
    h ^= s[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  return h ^ (h >> 29);
}

void StateRegistry::grow() {
  std::vector<StateId> bigger(table_.size() * 2, -1);
  std::size_t mask = bigger.size() - 1;
  for (std::size_t id = 0; id < count_; ++id) {
    std::size_t slot = hash(get(static_cast<StateId>(id))) & mask;
    while (bigger[slot] >= 0) slot = (slot + 1) & mask;
    bigger[slot] = static_cast<StateId>(id);
  }
  table_.swap(bigger);
  mask_ = mask;
}

StateId StateRegistry::insert(const Word* state, bool& fresh) {
  std::size_t slot = hash(state) & mask_;
  while (table_[slot] >= 0) {
    if (std::memcmp(get(table_[slot]), state, sizeof(Word) * words_) == 0) {
      fresh = false;
      return table_[slot];
    }
    slot = (slot + 1) & mask_;
  }
  fresh = true;
  StateId id = static_cast<StateId>(count_++);
  pool_.insert(pool_.end(), state, state + words_);
  table_[slot] = id;
  if (count_ * 2 > table_.size()) grow();
  return id;
}

}  // namespace midas::planner
