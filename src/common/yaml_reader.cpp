#include "common/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <tuple>

namespace midas {
namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

}  // namespace

YamlReader::YamlReader(std::string_view text, std::string file, int max_depth)
    : file_(std::move(file)), root_(yaml::parse(text, file_, max_depth)) {}

SourceLocation YamlReader::at(const yaml::Node& n) const {
  if (!n.defined() || n.mark().line < 0) return SourceLocation{file_, 1, 1};
  return SourceLocation{file_, n.mark().line + 1, n.mark().column + 1};
}

void YamlReader::report(const SourceLocation& where, std::string message) {
  problems_.push_back({where, std::move(message)});
}

void YamlReader::fail(const SourceLocation& where, std::string message) {
  report(where, std::move(message));
  throw_all();
}

void YamlReader::keys(const yaml::Node& map, std::initializer_list<const char*> allowed, std::string_view where) {
  std::set<std::string> seen;
  for (auto it = map.entries().begin(); it != map.entries().end(); ++it) {
    if (!it->first.is_scalar()) {
      report(it->first, "a key of " + std::string(where) + " is not a plain name");
      continue;
    }
    const std::string& k = it->first.scalar();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      report(it->first, "unknown key " + quoted(k) + " in " + std::string(where) + " (expected " + list + ")");
    } else if (!seen.insert(k).second) {
      report(it->first, "key " + quoted(k) + " is given twice in " + std::string(where));
    }
  }
}

std::optional<std::string> YamlReader::text(const yaml::Node& n, std::string_view what) {
  if (!n || n.is_null()) return std::nullopt;
  if (!n.is_scalar()) {
    report(n, std::string(what) + " should be a single value");
    return std::nullopt;
  }
  return n.scalar();
}

std::optional<std::int64_t> YamlReader::integer(const yaml::Node& n, std::string_view what, std::int64_t min,
                                                std::int64_t max) {
  auto t = text(n, what);
  if (!t) return std::nullopt;
  std::int64_t v = 0;
  auto [end, ec] = std::from_chars(t->data(), t->data() + t->size(), v);
  if (ec != std::errc() || end != t->data() + t->size() || v < min || v > max) {
    report(n, std::string(what) + " is " + quoted(*t) + ": expected a whole number from " + std::to_string(min) +
                  " to " + std::to_string(max));
    return std::nullopt;
  }
  return v;
}

std::optional<double> YamlReader::number(const yaml::Node& n, std::string_view what) {
  auto t = text(n, what);
  if (!t) return std::nullopt;
  std::optional<double> v = n.number();
  if (!v || !std::isfinite(*v)) {
    report(n, std::string(what) + " is " + quoted(*t) + ": expected a number");
    return std::nullopt;
  }
  return v;
}

std::optional<bool> YamlReader::boolean(const yaml::Node& n, std::string_view what) {
  auto t = text(n, what);
  if (!t) return std::nullopt;
  if (*t == "true" || *t == "yes") return true;
  if (*t == "false" || *t == "no") return false;
  report(n, std::string(what) + " is " + quoted(*t) + ": expected true or false");
  return std::nullopt;
}

std::vector<yaml::Node> YamlReader::scalars(const yaml::Node& n, std::string_view what) {
  std::vector<yaml::Node> out;
  if (!n || n.is_null()) return out;
  if (n.is_scalar()) {
    out.push_back(n);
  } else if (n.is_sequence()) {
    for (const auto& item : n.items()) {
      if (item.is_scalar()) out.push_back(item);
      else report(item, std::string(what) + ": each entry is a single value");
    }
  } else {
    report(n, std::string(what) + " should be a list");
  }
  return out;
}

bool YamlReader::mapping(const yaml::Node& n, std::string_view what) {
  if (!n || n.is_null()) return false;
  if (n.is_map()) return true;
  report(n, std::string(what) + " should be a mapping (name: value lines)");
  return false;
}

void YamlReader::finish() {
  if (!problems_.empty()) throw_all();
}

void YamlReader::throw_all() {
  std::stable_sort(problems_.begin(), problems_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    // By file first: a reader may pass on another file's problems (a world file its map's).
    return std::tie(a.where.file, a.where.line, a.where.column) < std::tie(b.where.file, b.where.line, b.where.column);
  });
  std::vector<Diagnostic> out;
  out.swap(problems_);
  throw InputError(std::move(out));
}

}  // namespace midas
