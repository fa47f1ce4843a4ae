#pragma once
// Errors in user input carry where they happened, so that every front end (PDDL, plans, scenario
// XML, handler libraries, world files) reports them the same way: file:line:col: error: message,
// followed by the source line and a caret under the column.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace midas {

struct SourceLocation {
  std::string file;  // as the user named it; empty for text that came from no file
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
