#include "experiments/sweep/runner.hpp"

#include <CGAL/version.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <boost/version.hpp>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "build_commit.hpp"
#include "common/input_error.hpp"
#include "common/input_file.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "experiments/sweep/record.hpp"
#include "experiments/sweep/runs_file.hpp"

namespace vigil::sweep {

namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string command_output(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  if (pclose(pipe) != 0) return "";
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

// done/total, failures and ETA on stderr: one rewritten line on a terminal, else a line per 5 %
// of the jobs or per 30 s, whichever comes first.
class Progress {
 public:
  Progress(bool enabled, std::size_t total, std::size_t skipped)
      : enabled_(enabled), tty_(::isatty(2) == 1), total_(total), skipped_(skipped), start_(Clock::now()),
        last_(start_) {}
  void update(std::size_t ran, std::size_t failed, bool final = false) {
    if (!enabled_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t done = skipped_ + ran, todo = total_ - skipped_;
    const double eta = ran > 0 ? elapsed / ran * (todo - ran) : NAN;
    const std::size_t step = std::max<std::size_t>(1, todo / 20);
    if (!tty_ && !final && ran % step != 0 && std::chrono::duration<double>(now - last_).count() < 30) return;
    last_ = now;
    std::ostringstream line;
    line << "sweep: " << done << "/" << total_ << " jobs";
    if (skipped_) line << " (" << skipped_ << " resumed)";
    line << ", " << failed << " failed, elapsed " << format_duration(elapsed);
    if (!final) line << ", ETA " << format_duration(eta);
    if (tty_)
      std::cerr << "\r\033[K" << line.str() << (final ? "\n" : "") << std::flush;
    else
      std::cerr << line.str() << "\n" << std::flush;
  }

 private:
  bool enabled_, tty_;
  std::size_t total_, skipped_;
  Clock::time_point start_, last_;
};

// --- worker processes -------------------------------------------------------------------------
// Parent -> worker: "INDEX\n" per job. Worker -> parent: "LENGTH\n" + one record line. EOF on the
// job pipe tells a worker to exit; EOF on its result pipe tells the parent it is gone.

[[noreturn]] void worker_main(int jobs_fd, int results_fd, const SweepConfig& config, const std::vector<Job>& all,
                              const std::filesystem::path& maps_dir, const std::filesystem::path& out_dir) {
  EnvironmentCache cache(config, maps_dir);
  std::string buffer;
  char chunk[256];
  for (;;) {
    const auto nl = buffer.find('\n');
    if (nl == std::string::npos) {
      const ssize_t n = ::read(jobs_fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        std::cout.flush();  // _exit skips the stream buffers a planner may have written to
        std::cerr.flush();
        _exit(0);
      }
      buffer.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    const std::size_t index = std::stoul(buffer.substr(0, nl));
    buffer.erase(0, nl + 1);
    json record;
    try {
      record = to_json(run_job(config, all.at(index), cache, out_dir));
    } catch (...) {  // run_job records failures itself; this is the last line of defence
      record = to_json(failed_record(config, all.at(index), "error", "unexpected exception in the worker"));
    }
    const std::string line = record.dump();
    if (!write_all(results_fd, std::to_string(line.size()) + "\n" + line)) _exit(1);
  }
}

struct Worker {
  pid_t pid = -1;
  int jobs_fd = -1, results_fd = -1;
  std::optional<std::size_t> job;  // index into `all`
  Clock::time_point job_start;
  bool timed_out = false;
  std::string buffer;
};

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return "worker process killed by signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : "");
  }
  if (WIFEXITED(status)) return "worker process exited with status " + std::to_string(WEXITSTATUS(status));
  return "worker process ended";
}

class WorkerPool {
 public:
  WorkerPool(const SweepConfig& config, const std::vector<Job>& all, std::filesystem::path maps_dir,
             std::filesystem::path out_dir)
      : config_(config), all_(all), maps_dir_(std::move(maps_dir)), out_dir_(std::move(out_dir)) {}

  // Runs `todo` (indices into all) on `count` workers; `done(record)` is called in the parent for
  // every finished job, in completion order.
  template <class Done>
  void run(std::deque<std::size_t> todo, int count, Done done) {
    std::vector<Worker> workers;
    auto spawn = [&] {
      int jobs[2], results[2];
      if (::pipe(jobs) != 0 || ::pipe(results) != 0) throw std::runtime_error("pipe failed");
      std::cout.flush();
      std::cerr.flush();
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
      if (pid == 0) {
#ifdef __linux__
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed sweep takes its workers with it
        if (::getppid() != parent) _exit(1);
#endif
        ::signal(SIGPIPE, SIG_DFL);
        ::close(jobs[1]);
        ::close(results[0]);
        for (const auto& w : workers) {
          ::close(w.jobs_fd);
          ::close(w.results_fd);
        }
        for (const int fd : inherited_) ::close(fd);
        worker_main(jobs[0], results[1], config_, all_, maps_dir_, out_dir_);
      }
      (void)parent;
      ::close(jobs[0]);
      ::close(results[1]);
      Worker w;
      w.pid = pid;
      w.jobs_fd = jobs[1];
      w.results_fd = results[0];
      workers.push_back(std::move(w));
    };
    auto assign = [&](Worker& w) {
      if (todo.empty()) {
        if (w.jobs_fd >= 0) ::close(w.jobs_fd);  // no more work: the worker exits
        w.jobs_fd = -1;
        return;
      }
      w.job = todo.front();
      w.job_start = Clock::now();
      todo.pop_front();
      write_all(w.jobs_fd, std::to_string(*w.job) + "\n");  // a dead worker shows as EOF below
    };
    const int n = std::max(1, std::min<int>(count, static_cast<int>(todo.size())));
    for (int i = 0; i < n && !todo.empty(); ++i) {
      spawn();
      assign(workers.back());
    }
    while (!workers.empty()) {
      std::vector<pollfd> fds;
      for (const auto& w : workers) fds.push_back({w.results_fd, POLLIN, 0});
      // With a job time limit, wake up when the oldest running job reaches it.
      int wait_ms = -1;
      if (job_timeout_ > 0) {
        const auto now = Clock::now();
        for (auto& w : workers) {
          if (!w.job || w.timed_out) continue;
          const double left = job_timeout_ - std::chrono::duration<double>(now - w.job_start).count();
          if (left <= 0) {
            ::kill(w.pid, SIGKILL);  // its EOF below records the job as failed
            w.timed_out = true;
            continue;
          }
          const int ms = static_cast<int>(std::ceil(left * 1000));
          wait_ms = wait_ms < 0 ? ms : std::min(wait_ms, ms);
        }
      }
      if (::poll(fds.data(), fds.size(), wait_ms) < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("poll failed");
      }
      for (std::size_t i = workers.size(); i-- > 0;) {
        if (fds[i].revents == 0) continue;
        Worker& w = workers[i];
        char chunk[65536];
        const ssize_t got = ::read(w.results_fd, chunk, sizeof chunk);
        if (got < 0 && errno == EINTR) continue;
        if (got > 0) {
          w.buffer.append(chunk, static_cast<std::size_t>(got));
          for (;;) {  // complete frames
            const auto nl = w.buffer.find('\n');
            if (nl == std::string::npos) break;
            const std::size_t length = std::stoul(w.buffer.substr(0, nl));
            if (w.buffer.size() < nl + 1 + length) break;
            json record = json::parse(w.buffer.substr(nl + 1, length), nullptr, false);
            w.buffer.erase(0, nl + 1 + length);
            if (!w.job) continue;
            const std::size_t job = *w.job;
            w.job.reset();
            if (record.is_discarded() || !record.is_object() || record.value("job", "") != all_[job].id)
              record = to_json(failed_record(config_, all_[job], "crash", "worker sent a malformed record"));
            done(record);
            if (!w.timed_out) assign(w);  // a worker being killed gets no new job
          }
          continue;
        }
        // EOF: the worker is gone, finished or not.
        int status = 0;
        ::waitpid(w.pid, &status, 0);
        ::close(w.results_fd);
        if (w.jobs_fd >= 0) ::close(w.jobs_fd);
        if (w.job && w.timed_out) {
          std::ostringstream message;
          message << "job time limit of " << job_timeout_ << " s exceeded (worker killed)";
          done(to_json(failed_record(config_, all_[*w.job], "timeout", message.str())));
        } else if (w.job) {
          done(to_json(failed_record(config_, all_[*w.job], "crash", describe_exit(status))));
        }
        workers.erase(workers.begin() + static_cast<std::ptrdiff_t>(i));
        if (!todo.empty() && static_cast<int>(workers.size()) < n) {
          spawn();
          assign(workers.back());
        }
      }
    }
  }

  std::vector<int> inherited_;  // parent fds a worker must not hold (runs.jsonl)
  double job_timeout_ = 0;      // seconds per job, 0: none

 private:
  const SweepConfig& config_;
  const std::vector<Job>& all_;
  std::filesystem::path maps_dir_, out_dir_;
};

void make_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(dir.string(), 0, "cannot create the output directory" + (ec ? ": " + ec.message() : std::string()));
}

std::size_t expected_jobs(const json& resolved) {
  std::size_t seeds = 0, map_ranges = 0;
  for (const auto& a : resolved.at("algorithms")) seeds += a.at("seeds").size();
  for (const auto& m : resolved.at("maps")) map_ranges += m.contains("ranges") ? m.at("ranges").size() : resolved.at("ranges").size();
  return map_ranges * seeds;
}

}  // namespace

std::filesystem::path default_maps_dir() {
  if (const char* dir = std::getenv("VIGIL_MAPS_DIR"); dir != nullptr && *dir != 0) return dir;
  if (const char* dir = std::getenv("VIGIL_SHARED_DIR"); dir != nullptr && *dir != 0)
    return std::filesystem::path(dir) / "maps";
  return std::filesystem::path(VIGIL_SOURCE_DIR).parent_path() / "shared" / "maps";
}

json manifest_base() {
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  // git_commit is the commit the binary was built from (cmake/build_commit.cmake), which is what
  // made the records; checkout_commit is the source tree's at run time, which may have moved on.
  std::string checkout = command_output("git -C '" VIGIL_SOURCE_DIR "' rev-parse HEAD 2>/dev/null");
  std::string dirty;
  if (checkout.empty())
    checkout = "unknown";
  else
    dirty = command_output("git -C '" VIGIL_SOURCE_DIR "' status --porcelain --untracked-files=no 2>/dev/null");
  return {{"version", experiments::version()},
          {"git_commit", VIGIL_BUILD_COMMIT},
          {"git_dirty", VIGIL_BUILD_DIRTY != 0},
          {"checkout_commit", checkout},
          {"checkout_dirty", checkout != "unknown" && !dirty.empty()},
          {"compiler", __VERSION__},
          {"dependencies",
           {{"cgal", CGAL_VERSION_STR},
            {"boost", BOOST_LIB_VERSION},
            {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_PATCH)}}},
          {"host", host},
          {"start_time", utc_now()}};
}

// Says so when the binary and the source tree it came from are at different commits: the
// manifest then names the binary's, and the tree's code is not what ran.
static void warn_if_checkout_moved(const json& manifest) {
  const std::string built = manifest["git_commit"], checkout = manifest["checkout_commit"];
  if (built != "unknown" && checkout != "unknown" && built != checkout)
    std::cerr << "vigil: note: this binary was built at " << built.substr(0, 12) << ", the source tree "
              << VIGIL_SOURCE_DIR << " is at " << checkout.substr(0, 12)
              << " now; manifest.json records both (git_commit, checkout_commit)\n";
}

SweepSummary run_sweep(const SweepOptions& options) {
  const auto start = Clock::now();
  const SweepConfig config = load_config(options.config, options.maps_dir);
  const auto all = enumerate_jobs(config);
  const auto mine = options.shard ? shard_jobs(all, *options.shard) : all;

  if (options.dry_run) {
    SweepSummary summary;
    summary.jobs = mine.size();
    return summary;
  }

  const auto& out = options.out_dir;
  const auto runs_path = out / "runs.jsonl", config_path = out / "config.json", manifest_path = out / "manifest.json";
  make_directory(out);
  const OutputLock lock(out);  // held until the sweep returns, records and manifest included
  const bool has_runs = std::filesystem::exists(runs_path) && std::filesystem::file_size(runs_path) > 0;
  if (has_runs && !options.resume)
    throw InputError(runs_path.string(), 0,
                     "holds the records of an earlier sweep; continue it with --resume or choose another --out");
  const std::string config_text = config.resolved.dump(2) + "\n";
  if (std::filesystem::exists(config_path)) {
    const json previous = read_json_file(config_path);
    if (previous != config.resolved && (options.resume || has_runs))
      throw InputError(config_path.string(), 0,
                       "is the resolved config of a different sweep than " + options.config.string() +
                           "; resume with the same config or choose another --out");
  }

  std::set<std::string> done_ids;
  if (options.resume) {
    const auto runs = read_runs(runs_path, true);
    std::set<std::string> known;
    for (const auto& job : all) known.insert(job.id);
    std::map<std::string, int> line_of;  // job id -> line of its record (records are lines 1, 2, ...)
    for (std::size_t k = 0; k < runs.records.size(); ++k) {
      const std::string id = runs.records[k]["job"].get<std::string>();
      const int line = static_cast<int>(k + 1);
      if (!known.count(id))
        throw InputError(runs_path.string(), line, "holds job \"" + id + "\", which is not a job of " + options.config.string());
      const auto [it, fresh] = line_of.emplace(id, line);
      if (!fresh)
        throw InputError(runs_path.string(), line,
                         "job \"" + id + "\" is recorded twice (first on line " + std::to_string(it->second) +
                             "); two sweeps wrote into this folder. Deduplicate it into a new folder with "
                             "vigil merge NEW " + out.string() + " and resume that");
      done_ids.insert(id);
    }
    if (runs.torn_tail && options.progress) std::cerr << "sweep: dropped a torn last line of " << runs_path.string() << "\n";
  }

  write_file_atomically(config_path, config_text);
  json manifest = manifest_base();
  if (options.progress) warn_if_checkout_moved(manifest);
  manifest["config"] = options.config.string();
  manifest["maps_dir"] = options.maps_dir.empty() ? "" : std::filesystem::absolute(options.maps_dir).string();
  manifest["command"] = options.command_line;
  manifest["workers"] = options.workers;
  manifest["shard"] = options.shard ? json(std::to_string(options.shard->index) + "/" + std::to_string(options.shard->count))
                                    : json(nullptr);
  manifest["jobs_in_config"] = all.size();
  manifest["jobs_in_shard"] = mine.size();
  if (options.resume && std::filesystem::exists(manifest_path)) {
    // Keep the first run's manifest and note each resumption.
    json previous = read_json_file(manifest_path);
    previous["resumed"].push_back(manifest);
    manifest = previous;
  }
  write_file_atomically(manifest_path, manifest.dump(2) + "\n");

  std::deque<std::size_t> todo;
  for (const auto& job : mine)
    if (!done_ids.count(job.id)) todo.push_back(job.index);

  SweepSummary summary;
  summary.jobs = mine.size();
  summary.skipped = mine.size() - todo.size();
  Progress progress(options.progress, mine.size(), summary.skipped);
  if (!todo.empty()) {
    const int fd = ::open(runs_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(runs_path.string(), 0, std::string("cannot open for appending: ") + std::strerror(errno));
    ::signal(SIGPIPE, SIG_IGN);  // a dead worker's pipe: seen as EOF instead
    WorkerPool pool(config, all, options.maps_dir, out);
    pool.inherited_.push_back(fd);
    pool.inherited_.push_back(lock.fd());
    pool.job_timeout_ = options.job_timeout;
    progress.update(0, 0);
    try {
      pool.run(todo, std::max(1, options.workers), [&](const json& record) {
        append_line(fd, record.dump() + "\n");
        ++summary.ran;
        if (record.value("status", "") != "ok") ++summary.failed;
        progress.update(summary.ran, summary.failed);
      });
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
  }
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  progress.update(summary.ran, summary.failed, true);
  return summary;
}

MergeSummary merge_outputs(const std::filesystem::path& out, const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError("vigil merge", 0, "no input directories");
  json config;
  std::map<std::string, std::pair<json, std::filesystem::path>> records;  // by job id
  json sources = json::array();
  MergeSummary summary;
  for (const auto& dir : dirs) {
    const auto config_path = dir / "config.json";
    if (!std::filesystem::exists(config_path)) throw InputError(config_path.string(), 0, "missing: not a sweep output");
    const json c = read_json_file(config_path);
    if (config.is_null())
      config = c;
    else if (c != config)
      throw InputError(config_path.string(), 0,
                       "differs from " + (dirs.front() / "config.json").string() + ": shards of different sweeps");
    const auto runs = read_runs(dir / "runs.jsonl", false);
    if (runs.torn_tail)
      throw InputError((dir / "runs.jsonl").string(), 0,
                       "ends in a torn line (the sweep was killed): finish it with vigil sweep --resume first");
    for (const auto& r : runs.records) {
      const std::string id = r["job"].get<std::string>();
      const auto it = records.find(id);
      if (it == records.end()) {
        records.emplace(id, std::make_pair(r, dir));
        continue;
      }
      ++summary.duplicates;
      if (experiments::without_timings(it->second.first) != experiments::without_timings(r))
        throw InputError((dir / "runs.jsonl").string(), 0,
                         "the record of job \"" + id + "\" differs from the one in " + it->second.second.string());
    }
    const auto manifest_path = dir / "manifest.json";
    sources.push_back({{"dir", std::filesystem::absolute(dir).string()},
                       {"manifest", std::filesystem::exists(manifest_path) ? read_json_file(manifest_path) : json(nullptr)}});
  }
  make_directory(out);
  const OutputLock lock(out);
  const auto runs_path = out / "runs.jsonl";
  if (std::filesystem::exists(runs_path) && std::filesystem::file_size(runs_path) > 0)
    throw InputError(runs_path.string(), 0, "exists and is not empty; merge into a new directory");
  std::string lines;
  for (const auto& [id, entry] : records) {
    lines += entry.first.dump() + "\n";
    if (entry.first.contains("solution_file") && entry.first["solution_file"].is_string()) {
      const std::string rel = entry.first["solution_file"].get<std::string>();
      const auto from = entry.second / rel, to = out / rel;
      if (std::filesystem::exists(from)) {
        std::filesystem::create_directories(to.parent_path());
        // Through the atomic writer, as every other output: a merge killed mid-copy leaves the
        // old file or none, never a truncated solution that a rerun would not notice.
        write_file_atomically(to, read_input_file(from));
      }
    }
  }
  write_file_atomically(out / "config.json", config.dump(2) + "\n");
  json manifest = manifest_base();
  manifest["merged_from"] = sources;
  write_file_atomically(out / "manifest.json", manifest.dump(2) + "\n");
  write_file_atomically(runs_path, lines);
  summary.records = records.size();
  summary.expected = expected_jobs(config);
  return summary;
}

}  // namespace vigil::sweep
