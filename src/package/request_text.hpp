#pragma once
// Words of a request or a phrase (private to src/package): lower case, each with its offset.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"

namespace midas::package::text {

inline std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

inline std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

inline bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

struct Word {
  std::string text;  // lower case
  std::size_t at;    // offset in the request
};

// Split at white space; a sentence's final '.' or '!' is no part of the last word ("me.").
inline std::vector<Word> words_of(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) out.push_back(Word{lower(s.substr(start, i - start)), start});
  }
  if (!out.empty()) {
    std::string& last = out.back().text;
    while (!last.empty() && (last.back() == '.' || last.back() == '!')) last.pop_back();
    if (last.empty()) out.pop_back();
  }
  return out;
}

[[noreturn]] inline void goal_error(std::size_t offset, std::string message) {
  throw InputError(Diagnostic{SourceLocation{"goal", 1, static_cast<int>(offset) + 1}, std::move(message)});
}

}  // namespace midas::package::text
