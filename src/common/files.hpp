#pragma once
// Reading inputs whole and writing outputs atomically, so that a failed run never leaves a
// half-written plan or scenario behind.
#include <string>
#include <string_view>

namespace midas {

// The whole file; throws InputError naming the file when it cannot be read.
std::string read_file(const std::string& path);

// Writes to a temporary file beside `path`, then renames it over `path`. Throws std::runtime_error
// naming the file on failure, and leaves any previous file at `path` untouched.
void write_file_atomically(const std::string& path, std::string_view contents);

}  // namespace midas
