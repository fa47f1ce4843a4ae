#include "robot/component.hpp"

#include <cctype>
#include <cstdio>

namespace midas::robot {
namespace {

[[noreturn]] void bad_arg(const Command& c, std::string_view name, std::string_view what) {
  throw CommandError(c.component + "." + c.verb + ": argument '" + std::string(name) + "' " + std::string(what));
}

template <class T>
const T& typed_arg(const Command& c, std::string_view name, std::string_view type) {
  auto it = c.args.find(name);
  if (it == c.args.end()) bad_arg(c, name, "is missing");
  const T* v = std::get_if<T>(&it->second);
  if (!v) bad_arg(c, name, "is not " + std::string(type) + " (" + field_text(it->second) + ")");
  return *v;
}

}  // namespace

const std::string& string_arg(const Command& c, std::string_view name) {
  return typed_arg<std::string>(c, name, "a string");
}
std::int64_t integer_arg(const Command& c, std::string_view name) {
  return typed_arg<std::int64_t>(c, name, "an integer");
}
bool boolean_arg(const Command& c, std::string_view name) { return typed_arg<bool>(c, name, "a boolean"); }

std::string field_text(const FieldValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) {
    bool bare = !s->empty();
    for (char ch : *s)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) bare = false;
    return bare ? *s : "\"" + *s + "\"";
  }
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", std::get<double>(v));
  return buf;
}

namespace {
std::string fields_text(const Fields& f) {
  std::string out = "(";
  bool first = true;
  for (const auto& [k, v] : f) {
    if (!first) out += ", ";
    first = false;
    out += k + "=" + field_text(v);
  }
  return out + ")";
}
}  // namespace

std::string command_text(const Command& c) {
  return c.component + "." + c.verb + fields_text(c.args) + " #" + std::to_string(c.request_id);
}

std::string event_text(const Event& e) {
  std::string out = e.name + (e.fields.empty() ? "" : fields_text(e.fields));
  if (e.request_id) out += " #" + std::to_string(e.request_id);
  return out;
}

}  // namespace midas::robot
