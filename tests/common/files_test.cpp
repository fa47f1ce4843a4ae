// FileText: a regular file's text mapped, other files read, and the errors read_file gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "common/diagnostic.hpp"
#include "common/files.hpp"

namespace midas {
namespace {

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("midas-files-test-" + std::to_string(::getpid()) + "-" + name)).string();
}

TEST(FileText, HoldsTheTextOfARegularFile) {
  std::string path = scratch("a.xml");
  std::string text = "<a>\n" + std::string(100000, 'x') + "\n</a>\n";
  write_file_atomically(path, text);
  FileText file(path);
  EXPECT_EQ(file.text(), text);
  EXPECT_EQ(file.text(), read_file(path));
  FileText moved(std::move(file));
  EXPECT_EQ(moved.text(), text);
  FileText assigned(path);
  assigned = std::move(moved);
  EXPECT_EQ(assigned.text(), text);
  std::filesystem::remove(path);
}

TEST(FileText, ReadsEmptyAndSpecialFiles) {
  std::string path = scratch("empty.xml");
  write_file_atomically(path, "");
  EXPECT_EQ(FileText(path).text(), "");
  std::filesystem::remove(path);
  // /proc files report no size: read as they come, as read_file does.
  EXPECT_NE(FileText("/proc/self/status").text().find("Name:"), std::string_view::npos);
}

TEST(FileText, NamesTheFileItCannotRead) {
  std::string missing = scratch("missing.xml");
  try {
    FileText file(missing);
    FAIL() << "read a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).where.file, missing);
    EXPECT_NE(e.diagnostics().at(0).message.find("cannot read file"), std::string::npos);
  }
  try {
    FileText dir(std::filesystem::temp_directory_path().string());
    FAIL() << "read a directory";
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostics().at(0).message.find("is a directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace midas
