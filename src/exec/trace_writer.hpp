#pragma once
// The executor's trace, one JSON object per line (JSON Lines). Each line goes to the kernel with
// one write() as soon as it is complete, with no user-space buffer in between, so that a process
// killed at any moment leaves every line it had finished and nothing half-written. (That protects
// against a crash of midas, not against a power cut: there is no fsync per line.)
#include <cstdint>
#include <string>
#include <string_view>

#include "exec/handler.hpp"

namespace midas::exec {

class TraceWriter {
 public:
  // Creates or truncates `path`; throws std::runtime_error naming the file when it cannot.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // One line: begin(), then fields, then end() writes it.
  //   {"tick":12,"time":0.12,"kind":"call", ...}
  void begin(std::uint64_t tick, Duration time, std::string_view kind);
  void field(std::string_view key, std::string_view text);
  void field(std::string_view key, const char* text) { field(key, std::string_view(text)); }
  void field(std::string_view key, std::int64_t number);
  void field(std::string_view key, bool flag);
  void value_field(std::string_view key, const Value& value);
  void null_field(std::string_view key);
  // A field whose value the caller appends as JSON to buffer() right after.
  void key(std::string_view key);
  std::string& buffer() { return line_; }
  void end();

  // Empty while every line was written; else why writing stopped (the run goes on without trace).
  const std::string& error() const { return error_; }

 private:
  int fd_ = -1;
  std::string path_;
  std::string line_;
  std::string error_;
};

}  // namespace midas::exec
