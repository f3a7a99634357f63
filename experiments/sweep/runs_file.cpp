#include "experiments/sweep/runs_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "common/json_input.hpp"
#include "common/output_file.hpp"

namespace vigil::sweep {

RunsFile read_runs(const std::filesystem::path& path, bool repair) {
  RunsFile result;
  std::ifstream in(path, std::ios::binary);
  if (!in) return result;
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::size_t pos = 0, good_end = 0;
  int line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const auto nl = text.find('\n', pos);
    const bool last = nl == std::string::npos || nl + 1 == text.size();
    const std::string line = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    nlohmann::json record = nl == std::string::npos ? nlohmann::json(nlohmann::json::value_t::discarded)
                                                    : nlohmann::json::parse(line, nullptr, false);
    const bool ok = !record.is_discarded() && record.is_object() && record.contains("job") && record["job"].is_string();
    if (!ok) {
      if (!last) throw InputError(path.string(), line_no, "not a job record (a JSON object with \"job\")");
      result.torn_tail = true;
      break;
    }
    result.records.push_back(std::move(record));
    pos = nl + 1;
    good_end = pos;
  }
  if (result.torn_tail && repair) std::filesystem::resize_file(path, good_end);
  return result;
}

bool write_all(int fd, const std::string& data) {
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

void append_line(int fd, const std::string& line) {
  if (!write_all(fd, line)) throw std::system_error(errno, std::generic_category(), "writing runs.jsonl");
  ::fdatasync(fd);
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) { write_output_file(path, text); }

OutputLock::OutputLock(const std::filesystem::path& dir) {
  const auto path = dir / "sweep.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path.string(), 0, std::string("cannot open the lock file: ") + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char text[32] = {};
    const ssize_t got = ::pread(fd_, text, sizeof text - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw InputError(path.string(), 0, std::string("cannot lock the output folder: ") + std::strerror(error));
    std::string holder = got > 0 ? std::string(text, static_cast<std::size_t>(got)) : "";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw InputError(path.string(), 0,
                     "the output folder is locked by another vigil sweep or merge (pid " +
                         (holder.empty() ? std::string("unknown") : holder) +
                         "); wait for it to finish or choose another --out");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    ::close(fd_);
    throw InputError(path.string(), 0, std::string("cannot write the lock file: ") + std::strerror(errno));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  return parse_json_input(read_input_file(path), path.string());
}

}  // namespace vigil::sweep
