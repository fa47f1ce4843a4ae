#pragma once
// Reading a YAML input file of a robot package (robot description, words, requests, ...) with
// every problem at its file:line:col, all of them listed at once: a reader reports what is wrong
// and goes on, and finish() throws them together.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/diagnostic.hpp"
#include "common/yaml_node.hpp"

namespace midas {

class YamlReader {
 public:
  // Parses `text` (yaml::parse); a YAML syntax error, or lists and mappings nested more than
  // `max_depth` deep, throws InputError at once with its location (nothing after it can be read).
  YamlReader(std::string_view text, std::string file, int max_depth = 64);

  // The document; const, so that looking a key up never adds it.
  const yaml::Node& root() const { return root_; }
  const std::string& file() const { return file_; }

  SourceLocation at(const yaml::Node& n) const;
  void report(const SourceLocation& where, std::string message);
  void report(const yaml::Node& n, std::string message) { report(at(n), std::move(message)); }
  // Reports, then throws InputError with everything reported so far: for a problem after which
  // the file cannot be read on.
  [[noreturn]] void fail(const SourceLocation& where, std::string message);
  bool ok() const { return problems_.empty(); }

  // Reports keys of `map` that are not `allowed` (naming the allowed ones) and keys given twice.
  void keys(const yaml::Node& map, std::initializer_list<const char*> allowed, std::string_view where);
  // A scalar; nullopt (reported) when `n` is a list or mapping, nullopt (silently) when absent.
  std::optional<std::string> text(const yaml::Node& n, std::string_view what);
  std::optional<std::int64_t> integer(const yaml::Node& n, std::string_view what, std::int64_t min, std::int64_t max);
  std::optional<double> number(const yaml::Node& n, std::string_view what);
  std::optional<bool> boolean(const yaml::Node& n, std::string_view what);
  // The scalars of a list, or one scalar standing for a list of one; reports anything else.
  std::vector<yaml::Node> scalars(const yaml::Node& n, std::string_view what);
  // Whether `n` is a mapping; reports it when it is present and is not.
  bool mapping(const yaml::Node& n, std::string_view what);

  // Throws InputError with every problem reported, in file order; does nothing when none was.
  void finish();

 private:
  [[noreturn]] void throw_all();  // sorted in file order

  std::string file_;
  yaml::Node root_;
  std::vector<Diagnostic> problems_;
};

}  // namespace midas
