#pragma once
// Turning byte offsets into line and column: pugixml and the handler-call parser report offsets,
// users want file:line:col.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::scenario {

// Line and column (1-based, columns in bytes) of `offset` in `text`.
SourceLocation location_at(std::string_view text, std::size_t offset, const std::string& file);

// The location `offset` bytes after `start`, where `text` is the source that begins at `start`:
// follows line breaks inside `text`.
SourceLocation advance(const SourceLocation& start, std::string_view text, std::size_t offset);

// Line starts of a text, for many look-ups in a large file (binary search instead of a scan).
class LineIndex {
 public:
  LineIndex(std::string_view text, std::string file);
  SourceLocation at(std::size_t offset) const;
  const std::string& file() const { return file_; }

 private:
  std::vector<std::size_t> starts_;
  std::size_t size_;
  std::string file_;
};

}  // namespace midas::scenario
