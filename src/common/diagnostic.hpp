#pragma once
// Errors in user input carry where they happened, so that every front end (PDDL, plans, scenario
// XML, handler libraries, world files) reports them the same way: file:line:col: error: message,
// followed by the source line and a caret under the column.
#include <compare>
#include <iosfwd>
#include <memory>  // for the files that include it through this header
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace midas {

// The name of a source file, shared by every location in that file instead of copied into each:
// a 100,000-state scenario holds half a million locations, and copying the name into each cost
// more than parsing its XML. Reads like a const std::string. Each distinct name is kept once for
// the life of the process, so that a location is 16 bytes and copying one copies a pointer, with
// no reference count to update: a program names few sources (the supervisor, which names each
// plan's scenario after its goal, keeps one string per distinct goal).
class FileName {
 public:
  FileName() = default;
  FileName(const std::string& name);  // NOLINT: implicit, as the std::string it replaces
  FileName(const char* name);         // NOLINT
  explicit FileName(std::string_view name);

  const std::string& str() const;
  operator const std::string&() const { return str(); }  // NOLINT
  const char* c_str() const { return str().c_str(); }
  bool empty() const { return !name_ || name_->empty(); }
  std::size_t size() const { return name_ ? name_->size() : 0; }

  friend bool operator==(const FileName& a, const FileName& b) { return a.name_ == b.name_ || a.str() == b.str(); }
  friend bool operator==(const FileName& a, const std::string& b) { return a.str() == b; }
  friend bool operator==(const FileName& a, const char* b) { return a.str() == b; }
  friend std::strong_ordering operator<=>(const FileName& a, const FileName& b) { return a.str() <=> b.str(); }
  friend std::strong_ordering operator<=>(const FileName& a, const std::string& b) { return a.str() <=> b; }
  friend std::strong_ordering operator<=>(const FileName& a, const char* b) { return a.str() <=> std::string_view(b); }
  friend std::string operator+(const FileName& a, std::string_view b) { return std::string(a.str()).append(b); }
  friend std::string operator+(std::string_view a, const FileName& b) { return std::string(a).append(b.str()); }
  friend std::ostream& operator<<(std::ostream& out, const FileName& f);

 private:
  const std::string* name_ = nullptr;  // null: no file
};

struct SourceLocation {
  FileName file;  // as the user named it; empty for text that came from no file
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
};

// Renders "file:line:col: error: message" and, when source text is given and the line is known,
// the offending line with a caret under the column.
std::string format_diagnostic(const Diagnostic& d, std::string_view source = {},
                              std::string_view severity = "error");

// An input error. It may carry several diagnostics (a loader that reports every problem at once).
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic d);
  explicit InputError(std::vector<Diagnostic> ds);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  // All diagnostics, each formatted with format_diagnostic against `source`.
  std::string format(std::string_view source = {}) const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace midas
