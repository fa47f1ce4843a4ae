#include "scenario/values.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

namespace midas::scenario {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// from_chars for double accepts "inf", "nan" and hex forms; a vector holds plain decimals only.
std::optional<double> parse_number(std::string_view s) {  // see parse_decimal
  if (s.empty()) return std::nullopt;
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E'))
      return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);  // from_chars refuses a leading '+'
  double v = 0;
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> parse_decimal(std::string_view text) { return parse_number(text); }

std::string_view type_name(ValueType t) {
  switch (t) {
    case ValueType::Integer: return "integer";
    case ValueType::Boolean: return "boolean";
    case ValueType::String: return "string";
    case ValueType::Vector: return "vector";
  }
  return "integer";
}

std::optional<ValueType> parse_type_name(std::string_view name) {
  std::string u = upper(name);
  if (u == "INTEGER") return ValueType::Integer;
  if (u == "BOOLEAN") return ValueType::Boolean;
  if (u == "STRING") return ValueType::String;
  if (u == "VECTOR") return ValueType::Vector;
  return std::nullopt;
}

Value default_value(ValueType t) {
  switch (t) {
    case ValueType::Integer: return std::int64_t{0};
    case ValueType::Boolean: return false;
    case ValueType::String: return std::string();
    case ValueType::Vector: return Vector{};
  }
  return std::int64_t{0};
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
  if (s.empty()) return std::nullopt;
  std::string_view digits = s;
  if (digits.front() == '+' || digits.front() == '-') digits.remove_prefix(1);
  if (digits.empty()) return std::nullopt;
  for (char c : digits)
    if (c < '0' || c > '9') return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<Vector> parse_vector(std::string_view text, std::string& why) {
  std::string_view s = trim(text);
  if (s.size() < 2 || s.front() != '(' || s.back() != ')') {
    why = "a VECTOR is written (n1,n2,...), not '" + std::string(text) + "'";
    return std::nullopt;
  }
  s = trim(s.substr(1, s.size() - 2));
  Vector out;
  if (s.empty()) return out;
  while (true) {
    std::size_t comma = s.find(',');
    std::string_view item = trim(s.substr(0, comma));
    auto v = parse_number(item);
    if (!v) {
      why = item.empty() ? std::string("a VECTOR element is missing between commas")
                         : std::string(1, '\'').append(item).append("' is not a number");
      return std::nullopt;
    }
    out.push_back(*v);
    if (comma == std::string_view::npos) break;
    s = s.substr(comma + 1);
  }
  return out;
}

std::optional<Value> parse_contents(std::string_view text, ValueType t, std::string& why) {
  switch (t) {
    case ValueType::Integer: {
      auto v = parse_integer(trim(text));
      if (!v) {
        why = "'" + std::string(text) + "' is not an INTEGER (a whole number that fits in 64 bits)";
        return std::nullopt;
      }
      return Value{*v};
    }
    case ValueType::Boolean: {
      std::string_view s = trim(text);
      if (s == "true") return Value{true};
      if (s == "false") return Value{false};
      why = "'" + std::string(text) + "' is not a BOOLEAN (true or false)";
      return std::nullopt;
    }
    case ValueType::String: return Value{std::string(text)};
    case ValueType::Vector: {
      auto v = parse_vector(text, why);
      if (!v) return std::nullopt;
      return Value{std::move(*v)};
    }
  }
  return std::nullopt;
}

std::string number_text(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string contents_text(const Value& v) {
  switch (type_of(v)) {
    case ValueType::Integer: return std::to_string(std::get<std::int64_t>(v));
    case ValueType::Boolean: return std::get<bool>(v) ? "true" : "false";
    case ValueType::String: return std::get<std::string>(v);
    case ValueType::Vector: {
      std::string out = "(";
      for (std::size_t i = 0; i < std::get<Vector>(v).size(); ++i) {
        if (i) out += ',';
        out += number_text(std::get<Vector>(v)[i]);
      }
      return out + ")";
    }
  }
  return {};
}

bool is_identifier(std::string_view s) {
  // ASCII, as the handler-call syntax: std::isalpha would follow the locale, and costs a call.
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (s.empty() || !letter(s.front())) return false;
  for (char c : s)
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

}  // namespace midas::scenario
