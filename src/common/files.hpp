#pragma once
// Reading inputs whole and writing outputs atomically, so that a failed run never leaves a
// half-written plan or scenario behind.
#include <string>
#include <string_view>

namespace midas {

// The whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::string& path);

// A file's whole text, mapped read-only when it is a regular file instead of copied: reading a
// 20 MB scenario with read() cost 22 ms and 5,000 fresh pages, mapping it 1.5 ms (its pages are
// already in the kernel's cache). Other files (pipes, /proc) are read as read_file does. A mapped
// file that another program truncates while it is mapped makes reading past the new end crash
// (SIGBUS): meant for inputs read once, at load time.
class FileText {
 public:
  explicit FileText(const std::string& path);  // throws InputError naming the file, as read_file
  ~FileText();
  FileText(FileText&& other) noexcept;
  FileText& operator=(FileText&& other) noexcept;
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;

  std::string_view text() const { return mapped_ ? std::string_view(mapped_, size_) : std::string_view(read_); }

 private:
  const char* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string read_;
};

// Writes to a temporary file beside `path`, then renames it over `path`. Throws std::runtime_error
// naming the file on failure, and leaves any previous file at `path` untouched.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace midas
