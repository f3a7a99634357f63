// The one way vigil writes an output file: the bytes go to a temporary file in the same folder,
// every write, the fsync and the close are checked, and only then is it renamed over the final
// name, so that no reader (and no failed or killed run) ever leaves a half-written file there.
#pragma once

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>

#include "common/input_error.hpp"

namespace vigil {

// Writes `data` to `path` atomically (temporary file "NAME.tmp.PID" beside it, fsync, rename).
// Any failure (missing folder, full disk, path is a directory, ...) removes the temporary file,
// leaves `path` as it was and throws InputError(path, 0, "cannot write (step): <reason>").
// A path that exists but is not a regular file (/dev/stdout, /dev/null, a FIFO) is written in
// place, with the same checks: renaming over a device would replace it. A symlink is followed.
inline void write_output_file(const std::filesystem::path& requested, std::string_view data) {
  std::error_code ec;
  const std::filesystem::path path =
      std::filesystem::is_symlink(requested, ec) ? std::filesystem::weakly_canonical(requested, ec) : requested;
  const auto type = std::filesystem::status(path, ec).type();
  if (type == std::filesystem::file_type::directory)
    throw InputError(requested.string(), 0, "cannot write: is a directory");
  const bool in_place = type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::regular;
  const std::filesystem::path tmp = in_place ? path : std::filesystem::path(path.string() + ".tmp." + std::to_string(::getpid()));
  auto fail = [&](const std::string& what, int error, bool remove) {
    if (remove && !in_place) ::unlink(tmp.c_str());
    throw InputError(requested.string(), 0, "cannot write (" + what + "): " + std::strerror(error));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(in_place ? "open" : "creating " + tmp.filename().string(), errno, false);
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : EIO;
      ::close(fd);
      fail("write", error, true);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (!in_place && ::fsync(fd) != 0) {
    const int error = errno;
    ::close(fd);
    fail("fsync", error, true);
  }
  if (::close(fd) != 0) fail("close", errno, true);
  if (!in_place && std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename", errno, true);
}

// Flushes standard output (C++ and C streams) and reports whether everything written to it
// arrived: `vigil ... > /dev/full` must not exit 0.
inline bool flush_stdout() {
  std::cout.flush();
  const bool ok = static_cast<bool>(std::cout) && std::fflush(stdout) == 0 && !std::ferror(stdout);
  return ok;
}

}  // namespace vigil
