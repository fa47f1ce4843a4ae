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

LineIndex::LineIndex(std::string_view text, FileName file) : text_(text), file_(std::move(file)) {}

namespace {

// Counts the line breaks in [from, to) of `text`.
std::size_t line_breaks(std::string_view text, std::size_t from, std::size_t to) {
  std::size_t n = 0;
  const char* end = text.data() + to;
  for (const char* p = text.data() + from; p < end; ++n) {
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
    if (!nl) break;
    p = static_cast<const char*>(nl) + 1;
  }
  return n;
}

}  // namespace

SourceLocation LineIndex::at(std::size_t offset) const {
  offset = std::min(offset, text_.size());
  if (offset >= offset_) {
    const char* begin = text_.data();
    const char* end = begin + offset;
    for (const char* p = begin + offset_; p < end;) {
      const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
      if (!nl) break;
      p = static_cast<const char*>(nl) + 1;
      ++line_;
      line_start_ = static_cast<std::size_t>(p - begin);
    }
  } else if (std::size_t back = line_breaks(text_, offset, offset_); back > 0) {
    // Behind the previous look-up and on an earlier line: count back, then find that line's start.
    line_ -= back;
    std::string_view before = text_.substr(0, offset);
    std::size_t nl = before.rfind('\n');
    line_start_ = nl == std::string_view::npos ? 0 : nl + 1;
  }
  offset_ = offset;
  return SourceLocation{file_, static_cast<int>(line_), static_cast<int>(offset - line_start_) + 1};
}

}  // namespace midas::scenario
