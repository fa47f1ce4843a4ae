#include "exec/trace_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/diagnostic.hpp"
#include "common/files.hpp"

namespace midas::exec {

using nlohmann::json;

const std::string* TraceLine::json(std::string_view key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return &v;
  return nullptr;
}

std::string TraceLine::text(std::string_view key) const {
  const std::string* v = json(key);
  if (!v) return {};
  if (!v->empty() && v->front() == '"') {
    try {
      return nlohmann::json::parse(*v).get<std::string>();
    } catch (const nlohmann::json::exception&) {
      return *v;
    }
  }
  return *v;
}

namespace {

// Deeper nesting than any trace record has; refusing it keeps the printer's recursion bounded.
constexpr int kMaxDepth = 32;

// 1-based column of the first bracket beyond kMaxDepth, or 0.
int too_deep(std::string_view line) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth) return static_cast<int>(i) + 1;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

TraceLine parse_line(std::string_view text, int number, const std::string& file) {
  auto fail = [&](int column, const std::string& message) -> TraceLine {
    throw InputError(Diagnostic{{file, number, column}, message});
  };
  if (int col = too_deep(text)) return fail(col, "trace line nested too deeply");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return fail(static_cast<int>(std::max<std::size_t>(e.byte, 1)), std::string("not a JSON trace record: ") + e.what());
  } catch (const json::exception& e) {  // a number too large for a double, ...
    return fail(1, std::string("not a JSON trace record: ") + e.what());
  }
  if (!j.is_object()) return fail(1, "a trace record is a JSON object");
  TraceLine line;
  line.line = number;
  auto tick = j.find("tick");
  if (tick == j.end() || !tick->is_number_unsigned()) return fail(1, "trace record without a \"tick\" count");
  line.tick = tick->get<std::uint64_t>();
  auto time = j.find("time");
  if (time == j.end() || !time->is_number()) return fail(1, "trace record without a \"time\" in seconds");
  line.time = time->get<double>();
  auto kind = j.find("kind");
  if (kind == j.end() || !kind->is_string()) return fail(1, "trace record without a \"kind\"");
  line.kind = kind->get<std::string>();
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "tick" || it.key() == "time" || it.key() == "kind") continue;
    line.fields.emplace_back(it.key(), it.value().dump(-1, ' ', false, json::error_handler_t::replace));
  }
  return line;
}

std::string value_of(const TraceLine& l, std::string_view key) {
  // Strings read better quoted in argument lists, numbers and booleans as they are.
  const std::string* v = l.json(key);
  return v ? *v : std::string("?");
}

std::string args_text(const std::string& args_json) {
  std::string out;
  try {
    json args = json::parse(args_json);
    if (!args.is_object()) return args_json;
    for (auto it = args.begin(); it != args.end(); ++it) {
      if (!out.empty()) out += ", ";
      out += it.key() + "=" + it.value().dump(-1, ' ', false, json::error_handler_t::replace);
    }
  } catch (const json::exception&) {
    return args_json;
  }
  return out;
}

}  // namespace

Trace read_trace(std::string_view text, const std::string& file) {
  Trace trace;
  std::size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    bool last_unterminated = nl == std::string_view::npos;
    std::string_view line = text.substr(start, last_unterminated ? std::string_view::npos : nl - start);
    ++number;
    start = last_unterminated ? text.size() : nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    if (last_unterminated) {
      try {
        trace.lines.push_back(parse_line(line, number, file));
      } catch (const InputError&) {
        trace.truncated = true;
      }
      break;
    }
    trace.lines.push_back(parse_line(line, number, file));
  }
  return trace;
}

Trace read_trace_file(const std::string& path) { return read_trace(read_file(path), path); }

std::string format_trace_line(const TraceLine& l) {
  char head[64];
  std::snprintf(head, sizeof head, "%7llu %9.3f s  ", static_cast<unsigned long long>(l.tick), l.time);
  std::string out = head;
  std::string agent = l.text("agent");
  std::string state = l.text("state");
  const std::string& k = l.kind;
  if (k == "run_start") {
    out += "run of scenario " + value_of(l, "scenario") + ", " + l.text("clock") + " clock, tick " +
           l.text("tick_period") + " s";
    try {
      json agents = json::parse(value_of(l, "agents"));
      if (agents.is_array()) {
        out += ", agents:";
        for (const auto& a : agents)
          if (a.is_object()) {
            out += ' ';
            out += a.value("name", std::string("?"));
            auto priority = a.find("priority");
            out += " (" + a.value("sequence", std::string("?")) + ", priority " +
                   (priority == a.end() ? std::string("?") : priority->dump()) + ")";
          }
      }
    } catch (const json::exception&) {
    }
    return out;
  }
  if (k == "run_end") {
    return out + "run ended: " + l.text("reason") + ", " + l.text("transitions") + " transitions, " + l.text("calls") +
           " handler calls" + (l.text("all_final") == "true" ? ", every agent in a final state" : "");
  }
  if (k == "event") {
    return out + "event " + l.text("name") + " (" + l.text("source") +
           (l.text("awaited") == "false" ? ", awaited by no trigger)" : ")");
  }
  out += agent.empty() ? std::string("?") : agent;
  out += "  ";
  if (k == "transition") {
    std::string from = l.text("from");
    return out + (from == "null" || from.empty() ? "starts in " : from + " -> ") + l.text("to");
  }
  if (k == "call") {
    out += state + " " + l.text("category") + " " + l.text("handler") + "(" + args_text(value_of(l, "args")) + ")";
    if (l.json("result")) out += " = " + value_of(l, "result");
    if (l.json("into")) out += " -> $" + l.text("into");
    return out;
  }
  if (k == "trigger") {
    std::string next = l.text("next");
    out += state + " fires on " + (l.text("on") == "event" ? "event " + l.text("event") : "condition " + l.text("handler"));
    return out + (next == "null" || next.empty() ? ", stays" : ", to " + next);
  }
  if (k == "set") return out + "$" + l.text("variable") + " = " + value_of(l, "value") + " (was " + value_of(l, "previous") + ")";
  if (k == "display") return out + "[" + l.text("type") + "] " + l.text("message");
  if (k == "log") return out + "log " + l.text("level") + ": " + l.text("message");
  if (k == "error") return out + state + " " + l.text("category") + " " + l.text("handler") + " failed: " + l.text("message");
  if (k == "refused") return out + "may not enter " + l.text("refused") + ": " + l.text("reason");
  if (k == "agent_end") return out + "ends " + l.text("status") + " in " + state;
  // A kind this printer does not know (a newer writer): every field as it is.
  out += k;
  for (const auto& [key, v] : l.fields)
    if (key != "agent") out += " " + key + "=" + v;
  return out;
}

}  // namespace midas::exec
