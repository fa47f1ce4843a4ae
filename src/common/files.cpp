#include "common/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "common/diagnostic.hpp"

namespace midas {

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(Diagnostic{{path, 0, 0}, "is a directory, not a file"});
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(Diagnostic{{path, 0, 0}, std::string("cannot read file: ") + std::strerror(errno)});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(Diagnostic{{path, 0, 0}, "error while reading file"});
  return std::move(buffer).str();
}

void write_file_atomically(const std::string& path, std::string_view contents) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write file: " + std::strerror(errno));
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": error while writing file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot replace file: " + std::strerror(err));
  }
}

}  // namespace midas
