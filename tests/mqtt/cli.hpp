#pragma once
// The `midas` command as a user runs it, for the MQTT tests: its exit status and its output
// (stdout and stderr together).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace midas::mqtt::testing {

struct CliRun {
  int status = -1;
  std::string out;
};

// `env` goes before the command ("MIDAS_BROKER_PASSWORD=x"); `timeout 300` ends a midas that
// hangs, with status 124, so that a test fails instead of waiting forever.
inline CliRun midas(const std::string& args, const std::string& env = "") {
  CliRun r;
  std::string cmd = (env.empty() ? "" : "env " + env + " ") + "timeout 300 " + MIDAS_BINARY + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) r.out.append(buf.data(), n);
  int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace midas::mqtt::testing
