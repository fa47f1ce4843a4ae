#pragma once
// examples/sam copied to a fresh temporary directory, with one door's entry of world.yaml changed,
// for tests that need a variant of the apartment (a door closed in the file, one with a sensor).
// Removed with the object.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "common/files.hpp"

namespace midas::testing {

inline const std::string kSamDir = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";

class SamCopy {
 public:
  // `fields` replaces the door's "open: true": "open: false, openable: false", "open: true, sensor: true".
  SamCopy(const std::string& door, const std::string& fields) {
    namespace fs = std::filesystem;
    static int n = 0;
    dir_ = (fs::temp_directory_path() / ("midas-sam-copy-" + std::to_string(::getpid()) + "-" + std::to_string(++n)))
               .string();
    fs::create_directories(dir_);
    for (const char* f : {"domain.pddl", "handlers.yaml", "map.yaml", "map.pgm"})
      fs::copy_file(kSamDir + "/" + f, fs::path(dir_) / f, fs::copy_options::overwrite_existing);
    std::string world = read_file(kSamDir + "/world.yaml");
    std::size_t at = world.find("{name: " + door + ",");
    std::size_t open = at == std::string::npos ? at : world.find("open: true", at);
    EXPECT_NE(open, std::string::npos) << "no door " << door << " open in examples/sam/world.yaml";
    if (open != std::string::npos) world.replace(open, 10, fields);
    write_file_atomically(dir_ + "/world.yaml", world);
  }
  ~SamCopy() { std::filesystem::remove_all(dir_); }
  SamCopy(const SamCopy&) = delete;
  SamCopy& operator=(const SamCopy&) = delete;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

}  // namespace midas::testing
