// runs.jsonl and the other files of a sweep output directory (experiments/README.md): reading
// records back (repairing the torn last line a killed sweep can leave), appending one record
// with a single write(), and writing whole files atomically.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vigil::sweep {

struct RunsFile {
  std::vector<nlohmann::json> records;
  bool torn_tail = false;  // the last line had no newline or was not JSON (dropped)
};

// Reads OUT/runs.jsonl (missing file: no records). A bad line before the last is an InputError
// naming its line; a bad last line is reported as torn_tail and, when `repair`, cut off the file.
RunsFile read_runs(const std::filesystem::path& path, bool repair);

// Writes all of `data` to `fd`, retrying short and interrupted writes; false on an error (errno set).
bool write_all(int fd, const std::string& data);

// Appends `line` (which must end in '\n') to the open file with one write() and fdatasync, so that
// a reader or a SIGKILL sees either the whole line or none of it.
void append_line(int fd, const std::string& line);

// common/output_file.hpp's write_output_file (temporary file, checked writes, fsync, rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// An exclusive flock(2) on DIR/sweep.lock, held while the object lives: `vigil sweep` (with or
// without --resume) and `vigil merge` take it before they read or write anything in their output
// folder, so a second process writing into the same folder fails at once (InputError, exit 1)
// naming the holder's pid, which the holder writes into the lock file. The lock dies with the
// process (also on SIGKILL); the file stays and is reused.
class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  int fd() const { return fd_; }  // for worker processes to close

 private:
  int fd_ = -1;
};

nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace vigil::sweep
