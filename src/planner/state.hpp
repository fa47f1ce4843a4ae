#pragma once
// States are bit sets over the task's facts, packed into 64-bit words. The registry stores each
// distinct state once, in one contiguous pool, so generating a state allocates nothing per state
// (the pool and the hash table grow geometrically).
#include <cstdint>
#include <cstring>
#include <vector>

#include "planner/task.hpp"

namespace midas::planner {

using Word = std::uint64_t;
using StateId = std::int32_t;

inline bool test(const Word* s, FactId f) { return (s[f >> 6] >> (f & 63)) & 1u; }
inline void set(Word* s, FactId f) { s[f >> 6] |= Word{1} << (f & 63); }
inline void clear(Word* s, FactId f) { s[f >> 6] &= ~(Word{1} << (f & 63)); }

class StateRegistry {
 public:
  explicit StateRegistry(int num_facts);

  int words() const { return words_; }
  std::size_t size() const { return count_; }
  const Word* get(StateId id) const { return pool_.data() + static_cast<std::size_t>(id) * words_; }
  // Returns the id of `state`, adding it when new; `fresh` tells which.
  StateId insert(const Word* state, bool& fresh);
  std::size_t bytes() const { return pool_.capacity() * sizeof(Word) + table_.capacity() * sizeof(StateId); }

 private:
  std::uint64_t hash(const Word* s) const;
  void grow();

  int words_;
  std::size_t count_ = 0;
  std::vector<Word> pool_;
  std::vector<StateId> table_;  // open addressing, -1 = empty
  std::size_t mask_;
};

}  // namespace midas::planner
