#include "scenario/xml_tokens.hpp"

#include <array>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace midas::scenario {
namespace {

// Character classes, looked up in one table: the tokenizer tests every byte of the file.
enum : unsigned char {
  kSpace = 1,       // blanks as XML counts them
  kNameStart = 2,   // may start a name (ASCII only: pugixml's names go on beyond it)
  kName = 4,        // may follow in a name
  kValueStop = 8,   // ends a plain run in an attribute value: quotes, '&', '<', tab, line breaks
  kTextStop = 16,   // ends a plain run in text: '&', '\r'
};
constexpr auto kClasses = [] {
  std::array<unsigned char, 256> t{};
  for (unsigned char c : {' ', '\t', '\n', '\r'}) t[c] |= kSpace;
  for (int c = 'a'; c <= 'z'; ++c) t[c] |= kNameStart | kName;
  for (int c = 'A'; c <= 'Z'; ++c) t[c] |= kNameStart | kName;
  for (int c = '0'; c <= '9'; ++c) t[c] |= kName;
  for (unsigned char c : {'_', ':'}) t[c] |= kNameStart | kName;
  for (unsigned char c : {'-', '.'}) t[c] |= kName;
  for (unsigned char c : {'"', '\'', '&', '<', '\t', '\n', '\r'}) t[c] |= kValueStop;
  for (unsigned char c : {'&', '\r'}) t[c] |= kTextStop;
  return t;
}();
bool has(char c, unsigned char cls) { return (kClasses[static_cast<unsigned char>(c)] & cls) != 0; }
bool is_space(char c) { return has(c, kSpace); }
bool is_name_char(char c) { return has(c, kName); }

bool starts_at(std::string_view t, std::size_t at, std::string_view s) { return t.substr(at, s.size()) == s; }

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Decodes the entity at s[i] (an '&') onto `out` and returns the index after it. A form that is
// not an entity keeps its '&', as pugixml does; a character reference pugixml would turn into
// a NUL byte or an overflowed number is left to pugixml.
std::size_t entity(std::string_view s, std::size_t i, std::string& out) {
  static constexpr struct {
    std::string_view name;
    char c;
  } kNamed[] = {{"lt;", '<'}, {"gt;", '>'}, {"amp;", '&'}, {"quot;", '"'}, {"apos;", '\''}};
  for (const auto& n : kNamed)
    if (starts_at(s, i + 1, n.name)) {
      out += n.c;
      return i + 1 + n.name.size();
    }
  if (i + 1 < s.size() && s[i + 1] == '#') {
    bool hex = i + 2 < s.size() && s[i + 2] == 'x';
    std::size_t j = i + (hex ? 3 : 2), first = j;
    unsigned long cp = 0;
    for (; j < s.size(); ++j) {
      char c = s[j];
      int digit = c >= '0' && c <= '9' ? c - '0'
                  : hex && c >= 'a' && c <= 'f' ? c - 'a' + 10
                  : hex && c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                : -1;
      if (digit < 0) break;
      if (j - first >= 7) throw NeedsDom{};
      cp = cp * (hex ? 16 : 10) + static_cast<unsigned long>(digit);
    }
    if (j > first && j < s.size() && s[j] == ';') {
      if (cp == 0 || cp > 0x10FFFF) throw NeedsDom{};
      append_utf8(out, cp);
      return j + 1;
    }
  }
  out += '&';
  return i + 1;
}

}  // namespace

XmlTokens::XmlTokens(std::string_view text) : t_(text) {
  if (std::memchr(t_.data(), '\0', t_.size()) || starts_at(t_, 0, "\xEF\xBB\xBF")) throw NeedsDom{};
}

std::size_t XmlTokens::name_end(std::size_t from) const {
  const char* const begin = t_.data();
  const char* const stop = begin + t_.size();
  const char* p = begin + from;
  if (p >= stop || !has(*p, kNameStart)) throw NeedsDom{};
  do ++p;
  while (p < stop && is_name_char(*p));
  if (p < stop && static_cast<unsigned char>(*p) >= 0x80) throw NeedsDom{};  // pugixml's names go on
  return static_cast<std::size_t>(p - begin);
}

void XmlTokens::next(XmlEvent& e) {
  if (pending_end_) {
    pending_end_ = false;
    e.kind = XmlEvent::Kind::End;
    e.depth = static_cast<int>(open_.size()) + 1;
    e.name = last_start_;
    if (open_.empty()) root_done_ = true;
    return;
  }
  for (;;) {
    if (pos_ >= t_.size()) {
      if (!root_done_) throw NeedsDom{};  // no root, or elements left open
      e.kind = XmlEvent::Kind::EndOfDocument;
      return;
    }
    if (t_[pos_] != '<') {
      if (text_event(e)) return;
      continue;
    }
    char second = pos_ + 1 < t_.size() ? t_[pos_ + 1] : '\0';
    if (second == '/') {
      end_tag(e);
      return;
    }
    if (second == '!') {
      if (starts_at(t_, pos_, "<!--")) {
        std::size_t end = t_.find("-->", pos_ + 4);
        if (end == std::string_view::npos) throw NeedsDom{};
        pos_ = end + 3;
        continue;
      }
      if (!starts_at(t_, pos_, "<![CDATA[")) throw NeedsDom{};  // a DOCTYPE, or no markup pugixml knows
      std::size_t end = t_.find("]]>", pos_ + 9);
      if (end == std::string_view::npos || open_.empty()) throw NeedsDom{};
      e.kind = XmlEvent::Kind::Text;
      e.depth = static_cast<int>(open_.size()) + 1;
      e.at = pos_ + 9;
      e.cdata = true;
      e.text = decode_text(pos_ + 9, end, false);
      pos_ = end + 3;
      return;
    }
    if (second == '?') {
      // The XML declaration, only at the very start; other processing instructions go to pugixml.
      std::size_t end = t_.find("?>", 5);
      if (pos_ != 0 || !starts_at(t_, 0, "<?xml") || t_.size() < 6 || !is_space(t_[5]) || end == std::string_view::npos)
        throw NeedsDom{};
      pos_ = end + 2;
      continue;
    }
    start_tag(e);
    return;
  }
}

bool XmlTokens::text_event(XmlEvent& e) {
  std::size_t from = pos_, k = pos_;
  while (k < t_.size() && is_space(t_[k])) ++k;
  if (k == t_.size() || t_[k] == '<') {  // blank text is not kept (pugixml without parse_ws_pcdata)
    pos_ = k;
    return false;
  }
  if (open_.empty()) throw NeedsDom{};  // text outside the root element
  const void* lt = std::memchr(t_.data() + k, '<', t_.size() - k);
  std::size_t to = lt ? static_cast<std::size_t>(static_cast<const char*>(lt) - t_.data()) : t_.size();
  pos_ = to;
  e.kind = XmlEvent::Kind::Text;
  e.depth = static_cast<int>(open_.size()) + 1;
  e.at = from;
  e.cdata = false;
  e.text = decode_text(from, to, true);
  return true;
}

std::string_view XmlTokens::decode_text(std::size_t from, std::size_t to, bool entities) {
  std::string_view raw = t_.substr(from, to - from);
  std::size_t k = 0;
  while (k < raw.size() && !(has(raw[k], kTextStop) && (entities || raw[k] == '\r'))) ++k;
  if (k == raw.size()) return raw;
  text_.assign(raw.substr(0, k));
  while (k < raw.size()) {
    char c = raw[k];
    if (c == '\r') {  // "\r\n" and a lone "\r" become "\n"
      text_ += '\n';
      k += k + 1 < raw.size() && raw[k + 1] == '\n' ? 2 : 1;
    } else if (c == '&' && entities) {
      k = entity(raw, k, text_);
    } else {
      text_ += c;
      ++k;
    }
  }
  return text_;
}

void XmlTokens::start_tag(XmlEvent& e) {
  if (root_done_) throw NeedsDom{};  // a second root element
  std::size_t lt = pos_;
  std::size_t p = name_end(lt + 1);
  std::string_view name = t_.substr(lt + 1, p - lt - 1);
  attributes_.clear();
  attribute_text_.clear();
  // First the attributes as they stand in the source; values that need decoding are decoded
  // afterwards into attribute_text_, which then no longer moves.
  struct Decode {
    std::size_t attribute, from, to;
  };
  Decode decode[16];
  std::size_t decodes = 0, decoded_size = 0;
  bool closes_itself = false;
  for (;;) {
    if (p >= t_.size()) throw NeedsDom{};
    char c = t_[p];
    if (c == '>') {
      ++p;
      break;
    }
    if (c == '/') {
      if (p + 1 >= t_.size() || t_[p + 1] != '>') throw NeedsDom{};
      p += 2;
      closes_itself = true;
      break;
    }
    if (!is_space(c)) throw NeedsDom{};
    while (p < t_.size() && is_space(t_[p])) ++p;
    if (p < t_.size() && (t_[p] == '>' || t_[p] == '/')) continue;
    std::size_t name_at = p;
    p = name_end(p);
    if (p + 1 >= t_.size() || t_[p] != '=' || (t_[p + 1] != '"' && t_[p + 1] != '\'')) throw NeedsDom{};
    const char quote = t_[p + 1];
    std::size_t value_at = p + 2, value_end = value_at;
    bool plain = true;  // nothing to decode
    for (;; ++value_end) {
      if (value_end >= t_.size()) throw NeedsDom{};
      char c = t_[value_end];
      if (!has(c, kValueStop)) continue;
      if (c == quote) break;
      if (c == '<') throw NeedsDom{};
      if (c != '"' && c != '\'') plain = false;
    }
    std::string_view raw = t_.substr(value_at, value_end - value_at);
    if (!plain) {
      if (decodes == std::size(decode)) throw NeedsDom{};
      decode[decodes++] = {attributes_.size(), value_at, value_end};
      decoded_size += raw.size();
    }
    attributes_.push_back({t_.substr(name_at, p - name_at), raw, name_at, value_at});
    p = value_end + 1;
  }
  if (decodes) {
    attribute_text_.reserve(decoded_size);
    std::size_t starts[std::size(decode)];
    for (std::size_t d = 0; d < decodes; ++d) {
      starts[d] = attribute_text_.size();
      std::string_view raw = t_.substr(decode[d].from, decode[d].to - decode[d].from);
      for (std::size_t k = 0; k < raw.size();) {
        char c = raw[k];
        if (c == '&') {
          k = entity(raw, k, attribute_text_);
        } else if (c == '\r') {  // attribute values: "\r\n" and each tab or line break become one space
          attribute_text_ += ' ';
          k += k + 1 < raw.size() && raw[k + 1] == '\n' ? 2 : 1;
        } else {
          attribute_text_ += c == '\t' || c == '\n' ? ' ' : c;
          ++k;
        }
      }
    }
    for (std::size_t d = 0; d < decodes; ++d) {
      std::size_t end = d + 1 < decodes ? starts[d + 1] : attribute_text_.size();
      attributes_[decode[d].attribute].value = std::string_view(attribute_text_).substr(starts[d], end - starts[d]);
    }
  }
  last_start_ = name;
  pos_ = p;
  e.kind = XmlEvent::Kind::Start;
  e.name = name;
  e.at = lt;
  e.attributes = attributes_;
  if (closes_itself) {
    pending_end_ = true;
    e.depth = static_cast<int>(open_.size()) + 1;
  } else {
    open_.push_back(name);
    e.depth = static_cast<int>(open_.size());
  }
}

void XmlTokens::end_tag(XmlEvent& e) {
  // Well formed, it names the open element and closes at once: compared as it stands, without
  // scanning a name. Anything else (a blank before '>', a mismatch) goes to pugixml.
  if (open_.empty()) throw NeedsDom{};
  std::string_view name = open_.back();
  std::size_t at = pos_ + 2, close = at + name.size();
  if (close >= t_.size() || t_[close] != '>') throw NeedsDom{};
  for (std::size_t k = 0; k < name.size(); ++k)  // short names: inline beats a call to memcmp
    if (t_[at + k] != name[k]) throw NeedsDom{};
  e.kind = XmlEvent::Kind::End;
  e.depth = static_cast<int>(open_.size());
  e.name = name;
  open_.pop_back();
  if (open_.empty()) root_done_ = true;
  pos_ = close + 1;
}

std::size_t XmlTokens::count_children(std::string_view child) const {
  // One pass over the element's text, 16 bytes at a time: a byte is looked at more closely only
  // where '<' stands before the first two letters of "<child" or of "</name" (the element's
  // end). Stopping at every '<' (one in 17 bytes of a plan's scenario) cost three times as much.
  const char* p = t_.data() + pos_;
  const char* const end = t_.data() + t_.size();
  std::string open = "<" + std::string(child), close = "</" + std::string(last_start_);
  auto word_at = [&](const char* at, const std::string& word) {
    return static_cast<std::size_t>(end - at) > word.size() && std::memcmp(at, word.data(), word.size()) == 0 &&
           !is_name_char(at[word.size()]);
  };
  std::size_t n = 0;
#if defined(__SSE2__)
  const __m128i lt = _mm_set1_epi8('<'), open1 = _mm_set1_epi8(open[1]), open2 = _mm_set1_epi8(open[2]),
                slash = _mm_set1_epi8('/'), close2 = _mm_set1_epi8(close[2]);
  auto eq = [](const char* at, __m128i c) {
    return static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(at)), c)));
  };
  for (; end - p >= 18; p += 16) {
    unsigned first = eq(p, lt);
    if (!first) continue;
    unsigned opens = first & eq(p + 1, open1) & eq(p + 2, open2);
    unsigned closes = first & eq(p + 1, slash) & eq(p + 2, close2);
    for (unsigned m = opens | closes; m; m &= m - 1) {
      const char* at = p + __builtin_ctz(m);
      if (at[1] == '/') {
        if (word_at(at, close)) return n;
      } else {
        n += word_at(at, open);
      }
    }
  }
#endif
  for (; p < end; ++p) {
    if (*p != '<') continue;
    if (word_at(p, close)) return n;
    n += word_at(p, open);
  }
  return n;
}

}  // namespace midas::scenario
