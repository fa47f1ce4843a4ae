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

// Line and column of many offsets in one large text. A reader asks in document order, so each
// look-up counts line breaks forward from the previous one (memchr over the bytes in between):
// no index of every line is built on the good path. A look-up behind the previous one (an error
// found late) counts again from the start. `text` must outlive the index.
class LineIndex {
 public:
  LineIndex(std::string_view text, FileName file);
  SourceLocation at(std::size_t offset) const;
  const FileName& file() const { return file_; }

 private:
  std::string_view text_;
  FileName file_;  // shared by every location it makes
  // The previous look-up: its offset, its line, and where that line starts.
  mutable std::size_t offset_ = 0, line_ = 1, line_start_ = 0;
};

}  // namespace midas::scenario
