#include "common/diagnostic.hpp"

#include <mutex>
#include <ostream>
#include <set>

namespace midas {
namespace {

// The one copy of `name`, kept until the process ends (and never destroyed, so that no static
// destructor can leave a location pointing nowhere). The name given last on this thread is found
// without the lock: a reader names one file many times.
const std::string* interned_name(std::string_view name) {
  thread_local const std::string* last = nullptr;
  if (last && *last == name) return last;
  static std::mutex lock;
  static auto* names = new std::set<std::string, std::less<>>();
  std::lock_guard<std::mutex> hold(lock);
  auto it = names->find(name);
  if (it == names->end()) it = names->emplace(name).first;
  last = &*it;
  return last;
}

std::string_view line_of(std::string_view source, int line) {
  int current = 1;
  std::size_t start = 0;
  while (current < line) {
    std::size_t nl = source.find('\n', start);
    if (nl == std::string_view::npos) return {};
    start = nl + 1;
    ++current;
  }
  std::size_t end = source.find('\n', start);
  if (end == std::string_view::npos) end = source.size();
  std::string_view text = source.substr(start, end - start);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return text;
}

std::string join_messages(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const auto& d : ds) {
    if (!out.empty()) out += '\n';
    out += format_diagnostic(d);
  }
  return out;
}

}  // namespace

FileName::FileName(const std::string& name) : FileName(std::string_view(name)) {}
FileName::FileName(const char* name) : FileName(std::string_view(name ? name : "")) {}
FileName::FileName(std::string_view name) {
  if (!name.empty()) name_ = interned_name(name);
}

const std::string& FileName::str() const {
  static const std::string none;
  return name_ ? *name_ : none;
}

std::ostream& operator<<(std::ostream& out, const FileName& f) { return out << f.str(); }

std::string format_diagnostic(const Diagnostic& d, std::string_view source, std::string_view severity) {
  std::string out;
  if (!d.where.file.empty()) out.append(d.where.file.str()).append(1, ':');
  if (d.where.line > 0) {
    out += std::to_string(d.where.line) + ":";
    if (d.where.column > 0) out += std::to_string(d.where.column) + ":";
  }
  if (!out.empty()) out += ' ';
  out += std::string(severity) + ": " + d.message;
  if (!source.empty() && d.where.line > 0) {
    std::string_view text = line_of(source, d.where.line);
    if (!text.empty()) {
      out += "\n  " + std::string(text) + "\n  ";
      // Keep tabs so that the caret lines up under the same column in a terminal.
      for (int i = 1; i < d.where.column && i - 1 < static_cast<int>(text.size()); ++i)
        out += text[i - 1] == '\t' ? '\t' : ' ';
      out += '^';
    }
  }
  return out;
}

InputError::InputError(Diagnostic d) : InputError(std::vector<Diagnostic>{std::move(d)}) {}

InputError::InputError(std::vector<Diagnostic> ds)
    : std::runtime_error(join_messages(ds)), diagnostics_(std::move(ds)) {}

std::string InputError::format(std::string_view source) const {
  std::string out;
  for (const auto& d : diagnostics_) {
    if (!out.empty()) out += '\n';
    out += format_diagnostic(d, source);
  }
  return out;
}

}  // namespace midas
