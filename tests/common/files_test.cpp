// FileText: a regular file's text mapped, other files read, and the errors read_file gives.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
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

namespace fs = std::filesystem;

// The message of the InputError that reading `path` (with a limit of `max_bytes`) throws, "" if none.
std::string read_error(const std::string& path, std::size_t max_bytes = kMaxInputBytes) {
  try {
    read_file(path, max_bytes);
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).where.file, path);
    return e.diagnostics().at(0).message;
  }
  return "";
}

TEST(ReadFile, RefusesDevicesInsteadOfReadingThemForEver) {
  EXPECT_EQ(read_error("/dev/zero"), "is a character device, not a file");
  EXPECT_EQ(read_error("/dev/null"), "is a character device, not a file");
  try {
    FileText zero("/dev/zero");
    FAIL() << "mapped /dev/zero";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).message, "is a character device, not a file");
  }
}

TEST(ReadFile, RefusesARegularFileBeyondTheLimitBeforeReadingIt) {
  std::string path = scratch("huge.pddl");
  { std::ofstream(path) << "(define"; }
  fs::resize_file(path, std::uintmax_t{1} << 40);  // a terabyte, sparse: reading it would never end
  EXPECT_EQ(read_error(path), "is 1048576.0 MB, larger than the 256.0 MB midas reads from such a file");
  EXPECT_THROW(FileText{path}, InputError);
  fs::resize_file(path, 2000);
  EXPECT_EQ(read_file(path, 2000).size(), 2000u);
  EXPECT_NE(read_error(path, 1999).find("larger than"), std::string::npos);
  fs::remove(path);
}

TEST(ReadFile, ReadsAPipeUpToTheLimit) {
  std::string fifo = scratch("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto writer = [&](std::size_t bytes) {
    return std::thread([&fifo, bytes] {
      int fd = ::open(fifo.c_str(), O_WRONLY);
      std::string chunk(4096, 'x');
      for (std::size_t done = 0; done < bytes;) {
        ssize_t n = ::write(fd, chunk.data(), std::min(chunk.size(), bytes - done));
        if (n <= 0) break;  // the reader gave up (EPIPE)
        done += static_cast<std::size_t>(n);
      }
      ::close(fd);
    });
  };
  std::thread small = writer(10000);
  EXPECT_EQ(read_file(fifo, 10000), std::string(10000, 'x'));
  small.join();
  std::signal(SIGPIPE, SIG_IGN);
  std::thread endless = writer(std::size_t{1} << 30);
  EXPECT_EQ(read_error(fifo, 100000), "larger than the 0.1 MB midas reads from such a file");
  endless.join();
  fs::remove(fifo);
}

// Whatever write_file_atomically left beside `path` besides `path` itself (temporary files).
std::vector<std::string> leftovers(const std::string& path) {
  std::vector<std::string> out;
  std::string stem = fs::path(path).filename().string();
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path()))
    if (e.path().filename().string().rfind(stem + ".tmp", 0) == 0) out.push_back(e.path().string());
  return out;
}

TEST(WriteFile, ReplacesARegularFileKeepingItsPermissions) {
  std::string path = scratch("plan.txt");
  write_file_atomically(path, "old");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomically(path, "new plan\n");
  EXPECT_EQ(read_file(path), "new plan\n");
  EXPECT_EQ(fs::status(path).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_TRUE(leftovers(path).empty());
  fs::remove(path);
}

TEST(WriteFile, KeepsASymlinkALinkAndWritesItsTarget) {
  std::string target = scratch("target.txt"), link = scratch("link.txt"), dangling = scratch("dangling.txt"),
              created = scratch("created.txt");
  write_file_atomically(target, "old");
  fs::create_symlink(fs::path(target).filename(), link);  // relative, as `ln -s` is mostly used
  write_file_atomically(link, "through the link");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(fs::read_symlink(link), fs::path(target).filename());
  EXPECT_EQ(read_file(target), "through the link");
  // A dangling link: its target is created, as the shell's `>` does.
  fs::create_symlink(created, dangling);
  write_file_atomically(dangling, "created");
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_EQ(read_file(created), "created");
  for (const auto& p : {target, link, dangling, created}) fs::remove(p);
}

TEST(WriteFile, WritesThroughAPipeInsteadOfReplacingIt) {
  std::string fifo = scratch("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] {
    std::ifstream in(fifo);
    got.assign(std::istreambuf_iterator<char>(in), {});
  });
  write_file_atomically(fifo, "down the pipe");
  reader.join();
  EXPECT_EQ(got, "down the pipe");
  EXPECT_TRUE(fs::is_fifo(fifo));
  fs::remove(fifo);
}

TEST(WriteFile, AFullDeviceIsAnErrorAndStaysADevice) {
  // Through a link to /dev/full: a writer that replaced what it was given would replace the link,
  // never the machine's device.
  std::string link = scratch("full");
  fs::create_symlink("/dev/full", link);
  try {
    write_file_atomically(link, "a plan");
    FAIL() << "wrote to /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  fs::remove(link);
  if (::geteuid() != 0) GTEST_SKIP() << "making a device node needs root";
  // A device of our own (the null device's numbers) where a root writer could replace it.
  std::string node = scratch("null");
  ASSERT_EQ(::mknod(node.c_str(), S_IFCHR | 0600, makedev(1, 3)), 0);
  write_file_atomically(node, "into the void");
  EXPECT_TRUE(fs::is_character_file(node));
  fs::remove(node);
}

TEST(WriteFile, RefusesADirectoryAndLeavesNothingBehind) {
  std::string dir = scratch("dir");
  fs::create_directory(dir);
  EXPECT_THROW(write_file_atomically(dir, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove(dir);
  EXPECT_THROW(write_file_atomically(scratch("no-such-dir") + "/plan.txt", "x"), std::runtime_error);
}

}  // namespace
}  // namespace midas
