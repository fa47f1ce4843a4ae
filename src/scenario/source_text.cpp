#include "scenario/source_text.hpp"

#include <algorithm>
#include <cstring>

namespace midas::scenario {

SourceLocation location_at(std::string_view text, std::size_t offset, const std::string& file) {
  return advance(SourceLocation{file, 1, 1}, text, offset);
}

SourceLocation advance(const SourceLocation& start, std::string_view text, std::size_t offset) {
  SourceLocation loc = start;
  if (loc.line <= 0) return loc;  // nothing to count from
  if (loc.column <= 0) loc.column = 1;
  offset = std::min(offset, text.size());
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++loc.line;
      loc.column = 1;
    } else {
      ++loc.column;
    }
  }
  return loc;
}

LineIndex::LineIndex(std::string_view text, std::string file) : size_(text.size()), file_(std::move(file)) {
  starts_.reserve(text.size() / 40 + 1);
  starts_.push_back(0);
  const char* begin = text.data();
  const char* end = begin + text.size();
  for (const char* p = begin; p < end;) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (!nl) break;
    p = static_cast<const char*>(nl) + 1;
    starts_.push_back(static_cast<std::size_t>(p - begin));
  }
}

SourceLocation LineIndex::at(std::size_t offset) const {
  offset = std::min(offset, size_);
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  std::size_t line = static_cast<std::size_t>(it - starts_.begin());  // >= 1: starts_[0] == 0
  return SourceLocation{file_, static_cast<int>(line), static_cast<int>(offset - starts_[line - 1]) + 1};
}

}  // namespace midas::scenario
