#include "plan/plan_io.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/diagnostic.hpp"

namespace midas::plan {
namespace {

// Shortest text that reads back as the same double; integers without a decimal point.
std::string number(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string sexpr(const PlanStep& s) {
  std::string out(1, '(');
  out += s.ground_name();
  out += ')';
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

class LineReader {
 public:
  LineReader(std::string_view line, int line_no, const std::string& file)
      : line_(line), line_no_(line_no), file_(file) {}

  [[noreturn]] void fail(std::size_t pos, const std::string& msg) const {
    throw InputError(Diagnostic{{file_, line_no_, static_cast<int>(pos) + 1}, msg});
  }
  void skip_space() {
    while (pos_ < line_.size() && std::isspace(static_cast<unsigned char>(line_[pos_]))) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ >= line_.size() || line_[pos_] == ';';
  }
  char peek() { return at_end() ? '\0' : line_[pos_]; }
  void expect(char c) {
    if (peek() != c) fail(pos_, std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string word() {
    skip_space();
    std::size_t start = pos_;
    while (pos_ < line_.size() && !std::isspace(static_cast<unsigned char>(line_[pos_])) &&
           line_[pos_] != '(' && line_[pos_] != ')' && line_[pos_] != '[' && line_[pos_] != ']' &&
           line_[pos_] != ';')
      ++pos_;
    if (start == pos_) fail(start, "expected a name");
    return lower(line_.substr(start, pos_ - start));
  }
  double number_until(char terminator) {
    skip_space();
    std::size_t start = pos_;
    while (pos_ < line_.size() && line_[pos_] != terminator && !std::isspace(static_cast<unsigned char>(line_[pos_])))
      ++pos_;
    double v = 0;
    auto text = line_.substr(start, pos_ - start);
    auto res = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() || !std::isfinite(v) || v < 0)
      fail(start, "expected a non-negative number");
    return v;
  }
  std::size_t pos() const { return pos_; }
  void set_pos(std::size_t p) { pos_ = p; }
  std::string_view rest() const { return line_.substr(pos_); }

 private:
  std::string_view line_;
  int line_no_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

Plan read_lines(std::string_view text, const std::string& file) {
  Plan plan;
  bool any_instant = false, any_without = false;
  int line_no = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    std::string_view line = text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    ++line_no;
    LineReader r(line, line_no, file);
    if (!r.at_end()) {
      PlanStep step;
      if (r.peek() != '(') {
        step.start = r.number_until(':');
        r.expect(':');
        any_instant = true;
      } else {
        any_without = true;
      }
      r.expect('(');
      step.action = r.word();
      while (r.peek() != ')') {
        if (r.at_end()) r.fail(r.pos(), "expected ')' to close the action");
        step.args.push_back(r.word());
      }
      r.expect(')');
      if (r.peek() == '[') {
        r.expect('[');
        step.duration = r.number_until(']');
        r.expect(']');
        step.cost = static_cast<std::int64_t>(std::llround(step.duration));
      }
      if (!r.at_end()) r.fail(r.pos(), "unexpected text after the action");
      plan.steps.push_back(std::move(step));
    }
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  if (any_instant && any_without)
    throw InputError(Diagnostic{{file, 0, 0}, "mixes steps with and without instants"});
  if (!any_instant) schedule_sequentially(plan);
  return plan;
}

Plan read_json(std::string_view text, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into line and column.
    std::size_t offset = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1, col = 1;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    throw InputError(Diagnostic{{file, line, col}, "invalid JSON plan"});
  }
  auto field_error = [&](const std::string& what) { return InputError(Diagnostic{{file, 0, 0}, what}); };
  if (!doc.is_object() || !doc.contains("plan") || !doc["plan"].is_array())
    throw field_error("JSON plan: expected an object with a \"plan\" array");
  Plan plan;
  std::size_t i = 0;
  for (const auto& j : doc["plan"]) {
    std::string where = "JSON plan: plan[" + std::to_string(i++) + "]";
    if (!j.is_object() || !j.contains("action") || !j["action"].is_string())
      throw field_error(where + ".action: expected a string");
    PlanStep step;
    step.action = lower(j["action"].get<std::string>());
    if (j.contains("args")) {
      if (!j["args"].is_array()) throw field_error(where + ".args: expected an array of strings");
      for (const auto& a : j["args"]) {
        if (!a.is_string()) throw field_error(where + ".args: expected an array of strings");
        step.args.push_back(lower(a.get<std::string>()));
      }
    }
    auto num = [&](const char* key, double fallback) {
      if (!j.contains(key)) return fallback;
      if (!j[key].is_number() || j[key].get<double>() < 0) throw field_error(where + "." + key + ": expected a non-negative number");
      return j[key].get<double>();
    };
    step.start = num("start", 0);
    step.duration = num("duration", 1);
    if (j.contains("cost")) {
      if (!j["cost"].is_number_integer() || j["cost"].get<std::int64_t>() < 0)
        throw field_error(where + ".cost: expected a non-negative integer");
      step.cost = j["cost"].get<std::int64_t>();
    }
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace

PlanFormat parse_plan_format(std::string_view name) {
  if (name == "table") return PlanFormat::Table;
  if (name == "ipc") return PlanFormat::Ipc;
  if (name == "json") return PlanFormat::Json;
  throw std::invalid_argument("unknown plan format '" + std::string(name) + "' (expected table, ipc or json)");
}

std::string write_plan(const Plan& plan, PlanFormat format) {
  std::string out;
  switch (format) {
    case PlanFormat::Table:
      for (const auto& s : plan.steps) out += number(s.start) + ": " + sexpr(s) + " [" + number(s.duration) + "]\n";
      break;
    case PlanFormat::Ipc: {
      bool unit = true;
      for (const auto& s : plan.steps) unit = unit && s.cost == 1;
      for (const auto& s : plan.steps) out += sexpr(s) + "\n";
      out += "; cost = " + std::to_string(plan.cost()) + (unit ? " (unit cost)" : " (general cost)") + "\n";
      break;
    }
    case PlanFormat::Json: {
      nlohmann::json steps = nlohmann::json::array();
      for (const auto& s : plan.steps)
        steps.push_back({{"action", s.action}, {"args", s.args}, {"start", s.start}, {"duration", s.duration}, {"cost", s.cost}});
      nlohmann::json doc = {{"plan", steps}, {"length", plan.steps.size()}, {"cost", plan.cost()}};
      out = doc.dump(2) + "\n";
      break;
    }
  }
  return out;
}

Plan read_plan(std::string_view text, const std::string& filename) {
  std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return read_json(text, filename);
  return read_lines(text, filename);
}

}  // namespace midas::plan
