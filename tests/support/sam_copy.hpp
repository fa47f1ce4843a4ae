#pragma once
// examples/sam copied to a fresh temporary directory, with one door's entry of world.yaml changed
// or any text of it replaced, for tests that need a variant of the apartment (a door closed in the
// file, one with a sensor, another scene). Removed with the object.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "common/files.hpp"

namespace midas::testing {

inline const std::string kSamDir = std::string(MIDAS_SOURCE_DIR) + "/examples/sam";

class SamCopy {
 public:
  SamCopy() : SamCopy("", "") {}
  // `fields` replaces the door's "open: true": "open: false, openable: false", "open: true, sensor: true".
  // No door: world.yaml as it is.
  SamCopy(const std::string& door, const std::string& fields) {
    namespace fs = std::filesystem;
    static int n = 0;
    dir_ = (fs::temp_directory_path() / ("midas-sam-copy-" + std::to_string(::getpid()) + "-" + std::to_string(++n)))
               .string();
    fs::create_directories(dir_);
    for (const auto& f : fs::directory_iterator(kSamDir))  // every file of the package
      if (f.is_regular_file())
        fs::copy_file(f.path(), fs::path(dir_) / f.path().filename(), fs::copy_options::overwrite_existing);
    std::string world = read_file(kSamDir + "/world.yaml");
    if (door.empty()) {
      write_file_atomically(dir_ + "/world.yaml", world);
      return;
    }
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
  // Replaces the first `text` of world.yaml by `by` (a test failure when it is not there).
  void replace(const std::string& text, const std::string& by) { replace_in("world.yaml", text, by); }
  // The same in another file of the package.
  void replace_in(const std::string& file, const std::string& text, const std::string& by) {
    std::string world = read_file(dir_ + "/" + file);
    std::size_t at = world.find(text);
    EXPECT_NE(at, std::string::npos) << "no '" << text << "' in examples/sam/" << file;
    if (at == std::string::npos) return;
    world.replace(at, text.size(), by);
    write_file_atomically(dir_ + "/" + file, world);
  }

 private:
  std::string dir_;
};

}  // namespace midas::testing
