#pragma once
// The `midas` command as a user runs it, from the source tree: its exit status, stdout and stderr
// apart, and a fresh temporary directory per test for the files it reads or writes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/files.hpp"

namespace midas::testing {

struct CliResult {
  int status;
  std::string out, err;
};

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("midas-cli-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs `midas ARGS` in the source directory (paths such as examples/sam/... are relative to it).
  CliResult midas(const std::string& args) {
    std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    std::string cmd = std::string("cd ") + MIDAS_SOURCE_DIR + " && " + MIDAS_BINARY + " " + args + " >" + out + " 2>" + err;
    int raw = std::system(cmd.c_str());
    return CliResult{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_file(out), read_file(err)};
  }
  // A path in the test's directory; with `text`, the file is written first.
  std::string file(const std::string& name, const std::string& text = "") {
    std::string path = (dir_ / name).string();
    if (!text.empty()) write_file_atomically(path, text);
    return path;
  }

  std::filesystem::path dir_;
};

}  // namespace midas::testing
