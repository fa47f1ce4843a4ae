#include "exec/trace_writer.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace midas::exec {

TraceWriter::TraceWriter(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot write trace: " + std::strerror(errno));
  line_.reserve(512);
}

TraceWriter::~TraceWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void TraceWriter::begin(std::uint64_t tick, Duration time, std::string_view kind) {
  line_.clear();
  line_ += "{\"tick\":";
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, tick);
  line_.append(buf, r.ptr);
  line_ += ",\"time\":";
  append_json_number(line_, static_cast<double>(time.count()) / 1e9);
  line_ += ",\"kind\":";
  append_json_string(line_, kind);
}

void TraceWriter::key(std::string_view k) {
  line_ += ',';
  append_json_string(line_, k);
  line_ += ':';
}

void TraceWriter::field(std::string_view k, std::string_view text) {
  key(k);
  append_json_string(line_, text);
}

void TraceWriter::field(std::string_view k, std::int64_t number) {
  key(k);
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, number);
  line_.append(buf, r.ptr);
}

void TraceWriter::field(std::string_view k, bool flag) {
  key(k);
  line_ += flag ? "true" : "false";
}

void TraceWriter::value_field(std::string_view k, const Value& value) {
  key(k);
  append_json_value(line_, value);
}

void TraceWriter::null_field(std::string_view k) {
  key(k);
  line_ += "null";
}

void TraceWriter::end() {
  line_ += "}\n";
  if (fd_ < 0) return;
  const char* p = line_.data();
  std::size_t left = line_.size();
  while (left > 0) {
    ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = path_ + ": trace write failed: " + std::strerror(errno);
      ::close(fd_);
      fd_ = -1;
      return;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

}  // namespace midas::exec
