// The one way vigil reads an input file (maps, TSPLIB, guard/solution JSON, configs, records):
// a directory is "is a directory", a missing file "file not found", and at most kMaxInputBytes
// are read, so that `vigil map info /dev/zero` is a clear error instead of std::bad_alloc.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"

namespace vigil {

inline constexpr std::size_t kMaxInputBytes = std::size_t{256} << 20;  // 256 MiB

// The whole file as bytes, or InputError(path, 0, problem).
inline std::string read_input_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxInputBytes) {
  const std::string source = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) throw InputError(source, 0, "file not found");
  if (status.type() == std::filesystem::file_type::directory)
    throw InputError(source, 0, "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source, 0, std::string("cannot open file: ") + std::strerror(errno));
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(source, 0,
                       "larger than " + std::to_string(max_bytes >> 20) + " MiB, the limit for an input file");
  }
  if (in.bad()) throw InputError(source, 0, "read error");
  return text;
}

}  // namespace vigil
