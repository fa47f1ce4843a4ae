#include "exec/values.hpp"

#include <charconv>
#include <cmath>

namespace midas::exec {

std::string_view type_label(ValueType t) {
  switch (t) {
    case ValueType::Integer: return "INTEGER";
    case ValueType::Boolean: return "BOOLEAN";
    case ValueType::String: return "STRING";
    case ValueType::Vector: return "VECTOR";
  }
  return "?";
}

namespace {

void append_number(std::string& out, double x) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

}  // namespace

void append_json_number(std::string& out, double x) {
  // JSON has no NaN or infinity; null keeps the line parseable.
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  append_number(out, x);
}

std::string value_text(const Value& v) {
  std::string out;
  switch (v.index()) {
    case 0: out = std::to_string(std::get<std::int64_t>(v)); break;
    case 1: out = std::get<bool>(v) ? "true" : "false"; break;
    case 2: append_json_string(out, std::get<std::string>(v)); break;
    default: {
      out += '(';
      bool first = true;
      for (double x : std::get<Vector>(v)) {
        if (!first) out += ',';
        first = false;
        append_number(out, x);
      }
      out += ')';
    }
  }
  return out;
}

namespace {

// Length of the well-formed UTF-8 sequence starting at text[i], or 0 when it is malformed.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char b = byte(i);
  std::size_t n = b >= 0xF0 && b <= 0xF4 ? 4 : b >= 0xE0 ? 3 : b >= 0xC2 && b < 0xE0 ? 2 : 0;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  unsigned char b1 = byte(i + 1);
  if (b == 0xE0 && b1 < 0xA0) return 0;   // overlong
  if (b == 0xED && b1 >= 0xA0) return 0;  // surrogate
  if (b == 0xF0 && b1 < 0x90) return 0;   // overlong
  if (b == 0xF4 && b1 >= 0x90) return 0;  // beyond U+10FFFF
  return n;
}

}  // namespace

void append_json_string(std::string& out, std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      // Malformed UTF-8 would make the whole trace line unreadable to a JSON parser.
      std::size_t n = utf8_length(text, i);
      if (n == 0) {
        out += "\\ufffd";
      } else {
        out.append(text.substr(i, n));
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (u < 0x20) {
          out += "\\u00";
          out += kHex[u >> 4];
          out += kHex[u & 15];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void append_json_value(std::string& out, const Value& v) {
  switch (v.index()) {
    case 0: {
      char buf[24];
      auto r = std::to_chars(buf, buf + sizeof buf, std::get<std::int64_t>(v));
      out.append(buf, r.ptr);
      break;
    }
    case 1: out += std::get<bool>(v) ? "true" : "false"; break;
    case 2: append_json_string(out, std::get<std::string>(v)); break;
    default: {
      out += '[';
      bool first = true;
      for (double x : std::get<Vector>(v)) {
        if (!first) out += ',';
        first = false;
        append_json_number(out, x);
      }
      out += ']';
    }
  }
}

}  // namespace midas::exec
