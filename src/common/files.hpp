#pragma once
// Reading inputs whole and writing outputs atomically, so that a failed run never leaves a
// half-written plan or scenario behind, and never replaces a device or a link with a file.
#include <cstddef>
#include <string>
#include <string_view>

namespace midas {

// The most midas reads from one input file unless its reader says otherwise.
inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;

// The whole file; throws InputError naming the file when it cannot be read. Only regular files
// and pipes are read: a device (/dev/zero, a terminal), a socket or a directory is refused, and
// so is more than `max_bytes` (a regular file's size is checked before anything is read).
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxInputBytes);

// A file's whole text, mapped read-only when it is a regular file instead of copied: reading a
// 20 MB scenario with read() cost 22 ms and 5,000 fresh pages, mapping it 1.5 ms (its pages are
// already in the kernel's cache). Other files (pipes, /proc) are read as read_file does. A mapped
// file that another program truncates while it is mapped makes reading past the new end crash
// (SIGBUS): meant for inputs read once, at load time.
class FileText {
 public:
  // Throws InputError naming the file, as read_file, with the same limit.
  explicit FileText(const std::string& path, std::size_t max_bytes = kMaxInputBytes);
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

// Writes `contents` to `path` as a plan or scenario output (`-o`): a regular file, or a path where
// nothing is yet, is replaced atomically (a temporary file beside it, renamed over it, with the old
// file's permissions), so that it is never seen half-written and the previous file stays
// untouched on failure. A symbolic link stays a link: the file it points to is replaced (or
// created). A pipe or a character device (/dev/null, a terminal, /dev/stdout) is written through,
// as the shell's `>` would, and never replaced by a file. A directory, a block device or a socket
// is refused. Throws std::runtime_error naming the path on any failure, a full device included.
void write_file_atomically(const std::string& path, std::string_view contents);

// Writes `contents` to standard output after what stdio holds; throws std::runtime_error when
// the write fails (a full disk, `> /dev/full`).
void write_stdout(std::string_view contents);

}  // namespace midas
