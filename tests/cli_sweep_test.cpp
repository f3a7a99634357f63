// `vigil sweep` / `vigil merge` end to end: smoke.json gives every record complete; records are a
// function of the config (repeat, -j 2, shards + merge all equal, timings aside); a sweep killed
// with SIGKILL resumes to exactly the uninterrupted result; a crashed worker's job is recorded as
// failed; bad configs and command lines give their message and exit code and run nothing.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "experiments/pipeline/pipeline.hpp"
#include "tests/test_support.hpp"

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const fs::path kRepo = fs::path(VIGIL_TEST_DATA).parent_path().parent_path();
const fs::path kSmoke = kRepo / "configs" / "smoke.json";

fs::path scratch() {
  static const fs::path dir = [] {
    auto d = fs::temp_directory_path() / ("vigil_cli_sweep_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// job id -> record without timings; fails the test on a duplicate id or an unparsable line.
std::map<std::string, json> records(const fs::path& out) {
  std::map<std::string, json> by_id;
  for (const auto& line : lines_of(out / "runs.jsonl")) {
    const json r = json::parse(line, nullptr, false);
    EXPECT_FALSE(r.is_discarded()) << line;
    if (r.is_discarded()) continue;
    EXPECT_TRUE(by_id.emplace(r["job"].get<std::string>(), vigil::experiments::without_timings(r)).second) << "duplicate " << r["job"];
  }
  return by_id;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The reference run of smoke.json, shared by the comparisons.
const fs::path& smoke_reference() {
  static const fs::path out = [] {
    const auto dir = scratch() / "smoke-ref";
    const auto r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(dir) + " -j 1");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir;
  }();
  return out;
}

TEST(CliSweep, SmokeConfigGivesEveryRecordCompleteAndTheOutputFiles) {
  const auto& out = smoke_reference();
  const auto config = json::parse(std::ifstream(kSmoke));
  std::size_t expected = 0;
  for (const auto& a : config["algorithms"]) expected += a.contains("seeds") ? a["seeds"].size() : config["seeds"].get<std::size_t>();
  expected *= config["maps"].size() * config["ranges"].size();
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), expected);
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), expected);
  for (const auto& [id, r] : recs) {
    EXPECT_EQ(r["status"], "ok") << id << ": " << r.value("error", "");
    EXPECT_GE(r["coverage"]["covered_fraction"].get<double>(), 1.0 - 1e-6) << id;
    EXPECT_EQ(r["job"], r["map_label"].get<std::string>() + "/d=" +
                            (r["range"].is_string() ? std::string("inf") : std::to_string(r["range"].get<int>())) + "/" +
                            r["algorithm"].get<std::string>() + "/seed=" + std::to_string(r["seed"].get<int>()));
    EXPECT_GT(r["guards"].get<int>(), 0);
    EXPECT_GE(r["tour"]["length"].get<double>(), r["tour"]["lower_bound"].get<double>() - 1e-6);
    for (const char* key : {"map", "disk_vertices", "planner", "params", "map_properties", "stats", "disturbance", "solution_file"})
      EXPECT_TRUE(r.contains(key)) << id << " lacks " << key;
    if (r["range"] == 5.0) {
      ASSERT_EQ(r["disturbance"]["range"].size(), 2u) << id;
      EXPECT_LE(r["disturbance"]["range"][1]["coverage_pct"].get<double>(),
                r["disturbance"]["range"][0]["coverage_pct"].get<double>() + 1e-9);  // 0.9 d sees no more than 0.98 d
    }
    if (r["range"] == 5.0) {  // smoke.json: position disturbance at d = 5 m only
      ASSERT_EQ(r["disturbance"]["position"].size(), 1u) << id;
      EXPECT_EQ(r["disturbance"]["position"][0]["coverage_pct"].size(), 3u);
      EXPECT_EQ(r["disturbance"]["position"][0]["sigma_a"], 0.14);
    } else {
      EXPECT_TRUE(r["disturbance"]["position"].empty()) << id;
      EXPECT_TRUE(r["disturbance"]["range"].empty()) << id;
    }
  }
  const auto manifest = json::parse(std::ifstream(out / "manifest.json"));
  for (const char* key : {"version", "git_commit", "git_dirty", "checkout_commit", "checkout_dirty", "compiler",
                          "dependencies", "host", "start_time"})
    EXPECT_TRUE(manifest.contains(key)) << key;
  // git_commit is the build's (a commit id, or "unknown" outside a git tree); checkout_commit is
  // the source tree's now, which `git rev-parse` here gives independently.
  const std::string built = manifest["git_commit"];
  EXPECT_TRUE(built == "unknown" || (built.size() == 40 && built.find_first_not_of("0123456789abcdef") == std::string::npos))
      << built;
  const auto head = vigil::test::run_vigil_in_shell("git -C " + q(kRepo) + " rev-parse HEAD 2>/dev/null");
  if (head.exit_code == 0 && !head.output.empty()) {
    EXPECT_EQ(manifest["checkout_commit"].get<std::string>() + "\n", head.output);
    EXPECT_NE(built, "unknown");
  }
  const auto resolved = json::parse(std::ifstream(out / "config.json"));
  EXPECT_EQ(resolved["disturbance"]["position"]["sigmas"][0]["sigma_a"], 0.14);
  // The resolved config is itself a config of the same jobs.
  const auto dry = vigil::test::run_vigil("sweep " + q(out / "config.json") + " --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.output;
  EXPECT_NE(dry.output.find("valid, " + std::to_string(expected) + " jobs"), std::string::npos) << dry.output;
}

TEST(CliSweep, RepeatAndTwoWorkersGiveIdenticalRecords) {
  const auto reference = records(smoke_reference());
  const auto again = scratch() / "smoke-again", two = scratch() / "smoke-j2";
  auto r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(again) + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(two) + " -j 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(records(again), reference);
  EXPECT_EQ(records(two), reference);
  // Byte for byte, once timings are gone.
  for (const auto& [id, rec] : records(two)) EXPECT_EQ(rec.dump(), reference.at(id).dump());
}

TEST(CliSweep, ShardsMergedEqualTheSingleRun) {
  const auto s1 = scratch() / "shard1", s2 = scratch() / "shard2", merged = scratch() / "merged";
  auto r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(s1) + " --shard 1/2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(s2) + " --shard 2/2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = records(s1), b = records(s2);
  EXPECT_FALSE(a.empty());
  EXPECT_FALSE(b.empty());
  for (const auto& [id, rec] : a) EXPECT_FALSE(b.count(id)) << id << " in both shards";
  // Merging a shard twice is harmless (identical duplicates).
  r = vigil::test::run_vigil("merge " + q(merged) + " " + q(s1) + " " + q(s2) + " " + q(s1));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(records(merged), records(smoke_reference()));
  EXPECT_EQ(json::parse(std::ifstream(merged / "config.json")), json::parse(std::ifstream(s1 / "config.json")));
  // Into a directory that already has records: refused.
  r = vigil::test::run_vigil("merge " + q(merged) + " " + q(s1));
  EXPECT_EQ(r.exit_code, 1) << r.output;

  // A conflicting duplicate is an error naming the job.
  const auto tampered = scratch() / "tampered";
  fs::create_directories(tampered);
  fs::copy_file(s1 / "config.json", tampered / "config.json");
  auto first = json::parse(lines_of(s1 / "runs.jsonl").front());
  first["guards"] = first["guards"].get<int>() + 1;
  write(tampered / "runs.jsonl", first.dump() + "\n");
  r = vigil::test::run_vigil("merge " + q(scratch() / "merged-bad") + " " + q(s1) + " " + q(tampered));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("the record of job \"" + first["job"].get<std::string>() + "\" differs"), std::string::npos)
      << r.output;
  // Outputs of different configs do not merge.
  auto other = json::parse(std::ifstream(s1 / "config.json"));
  other["seeds"] = json::array({7});
  write(tampered / "config.json", other.dump());
  write(tampered / "runs.jsonl", "");
  r = vigil::test::run_vigil("merge " + q(scratch() / "merged-bad2") + " " + q(s1) + " " + q(tampered));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("shards of different sweeps"), std::string::npos) << r.output;
}

// A config whose jobs take long enough (~0.5 s each) to interrupt.
fs::path slow_config() {
  const auto path = scratch() / "slow.json";
  write(path, R"({"maps": ["generated:office:1"], "ranges": [2],
                  "algorithms": [{"label": "RDS", "planner": "rds", "params": {"samples": 25}}],
                  "seeds": 6})");
  return path;
}

pid_t spawn_vigil(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    std::string exe = VIGIL_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until runs.jsonl has at least `n` lines (or the process ended); false on timeout.
bool wait_for_records(const fs::path& runs, std::size_t n, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(runs) && lines_of(runs).size() >= n) return true;
    int status;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

fs::path slow_reference_dir() { return scratch() / "slow-ref"; }

const std::map<std::string, json>& slow_reference() {
  static const auto recs = [] {
    const auto out = slow_reference_dir();
    const auto r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " -q");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return records(out);
  }();
  return recs;
}

TEST(CliSweep, KilledSweepResumesToTheUninterruptedResult) {
  const auto& reference = slow_reference();
  ASSERT_EQ(reference.size(), 6u);
  const auto out = scratch() / "killed";
  const pid_t pid = spawn_vigil({"sweep", slow_config().string(), "--out", out.string(), "-q"});
  ASSERT_TRUE(wait_for_records(out / "runs.jsonl", 1, pid)) << "the sweep ended before its first record";
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto partial = lines_of(out / "runs.jsonl");
  ASSERT_GE(partial.size(), 1u);
  ASSERT_LT(partial.size(), 6u) << "killed too late to test resumption";
  for (const auto& line : partial) EXPECT_FALSE(json::parse(line, nullptr, false).is_discarded()) << line;

  // Without --resume the finished work is protected.
  auto r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), partial.size());

  // A torn last line (a write cut short) is discarded on resume.
  std::ofstream(out / "runs.jsonl", std::ios::app) << R"({"job": "office-1/d=2/RDS/seed=6", "guar)";
  r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --resume -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(6 - partial.size()) + " jobs run"), std::string::npos) << r.output;
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), 6u);
  EXPECT_EQ(records(out), reference);

  // Resuming a finished sweep runs nothing; resuming with another config is refused.
  r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --resume -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 jobs run"), std::string::npos) << r.output;
  r = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(out) + " --resume -q");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("different sweep"), std::string::npos) << r.output;
}

// Reads the pid a sweep wrote into OUT/sweep.lock once it holds the lock (0 on timeout).
pid_t wait_for_lock_holder(const fs::path& out, pid_t pid) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    pid_t holder = 0;
    std::ifstream(out / "sweep.lock") >> holder;
    if (holder == pid) return holder;
    int status;
    if (::waitpid(pid, &status, WNOHANG) == pid) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return 0;
}

TEST(CliSweep, ASecondSweepOnTheSameFolderFailsAtOnceWithTheHoldersPid) {
  const auto& reference = slow_reference();
  const auto out = scratch() / "two-sweeps";
  const pid_t first = spawn_vigil({"sweep", slow_config().string(), "--out", out.string(), "-q"});
  ASSERT_EQ(wait_for_lock_holder(out, first), first) << "the first sweep never took the lock";
  // Stop the first sweep while it holds the lock, so the second certainly meets it (the first's
  // workers finish their job and wait on their pipes).
  ::kill(first, SIGSTOP);
  const std::string locked = "locked by another vigil sweep or merge (pid " + std::to_string(first) + ")";
  for (const std::string extra : {"", " --resume"}) {
    const auto r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + extra + " -q");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find((out / "sweep.lock").string() + ": the output folder is " + locked), std::string::npos)
        << r.output;
  }
  const auto merged = vigil::test::run_vigil("merge " + q(out) + " " + q(slow_reference_dir()));
  EXPECT_EQ(merged.exit_code, 1) << merged.output;
  EXPECT_NE(merged.output.find(locked), std::string::npos) << merged.output;
  ::kill(first, SIGCONT);
  int status = 0;
  ::waitpid(first, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), 6u);  // every job exactly once (records() checks duplicates)
  EXPECT_EQ(records(out), reference);
  // The lock went with its holder: a resume now runs nothing and succeeds.
  const auto again = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --resume -q");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("0 jobs run"), std::string::npos) << again.output;
}

TEST(CliSweep, ResumeRefusesDuplicateJobIdsWithTheirLines) {
  ASSERT_EQ(slow_reference().size(), 6u);  // writes slow_reference_dir()
  const auto out = scratch() / "duplicates";
  fs::create_directories(out);
  fs::copy(slow_reference_dir() / "config.json", out / "config.json");
  const auto lines = lines_of(slow_reference_dir() / "runs.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  std::ofstream runs(out / "runs.jsonl");
  runs << lines[0] << "\n" << lines[1] << "\n" << lines[0] << "\n";  // line 3 repeats line 1
  runs.close();
  const auto r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --resume -q");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string id = json::parse(lines[0])["job"].get<std::string>();
  EXPECT_NE(r.output.find((out / "runs.jsonl").string() + ":3: job \"" + id + "\" is recorded twice (first on line 1)"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(lines_of(out / "runs.jsonl").size(), 3u);  // nothing ran, nothing appended
}

TEST(CliSweep, CrashedWorkerIsRecordedAsFailedAndNotRetried) {
  const auto out = scratch() / "crash";
  const pid_t pid = spawn_vigil({"sweep", slow_config().string(), "--out", out.string(), "-q"});
  ASSERT_TRUE(wait_for_records(out / "runs.jsonl", 1, pid));
  // The worker now holds the next job.
  std::ifstream children("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children");
  pid_t worker = 0;
  children >> worker;
  ASSERT_GT(worker, 0) << "no worker process found";
  ::kill(worker, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), 6u);
  int crashed = 0;
  for (const auto& [id, r] : recs) {
    if (r["status"] == "ok") {
      EXPECT_EQ(r, slow_reference().at(id));
      continue;
    }
    ++crashed;
    EXPECT_EQ(r["error_kind"], "crash");
    EXPECT_NE(r["error"].get<std::string>().find("signal 9"), std::string::npos) << r["error"];
    EXPECT_EQ(r["seed"], slow_reference().at(id)["seed"]);  // same job, same seed: never a new one
  }
  EXPECT_EQ(crashed, 1);
  const auto again = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --resume -q");
  EXPECT_NE(again.output.find("0 jobs run"), std::string::npos) << again.output;  // failed jobs stay recorded
}

TEST(CliSweep, JobsOverTheTimeLimitAreRecordedAsTimeouts) {
  const auto out = scratch() / "timeout";
  const auto r = vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(out) + " --job-timeout 0.01 -j 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), 6u);
  for (const auto& [id, rec] : recs) {
    EXPECT_EQ(rec["status"], "failed") << id;
    EXPECT_EQ(rec["error_kind"], "timeout") << id;
  }
  EXPECT_EQ(vigil::test::run_vigil("sweep " + q(slow_config()) + " --out " + q(scratch() / "t2") + " --job-timeout -1").exit_code, 2);
}

TEST(CliSweep, BadConfigsAndCommandLinesGiveMessageAndExitCode) {
  const auto dir = scratch() / "bad";
  fs::create_directories(dir);
  struct Case {
    std::string config, args, message;
    int code;
  };
  const std::string ok_algorithms = R"("algorithms": [{"label": "CPP", "planner": "cpp"}], "seeds": 1)";
  const std::vector<Case> cases = {
      {R"({"maps": ["generated:office:1"], "ranges": [5], "algorithms": [{"label": "R", "planner": "rds", "params": {"samples": 0}}], "seeds": 1})",
       "", "$.algorithms[0].params.samples: expected integer in [1, 10000], got 0", 1},
      {R"({"maps": ["no/such/map.txt"], "ranges": [5], )" + ok_algorithms + "}", "", "$.maps[0]: ", 1},
      {R"({"maps": ["generated:office:1"], "ranges": [-5], )" + ok_algorithms + "}", "", "$.ranges[0]: expected a range in metres > 0", 1},
      {R"({"maps": ["generated:office:1"], "ranges": [5], "extra": 1, )" + ok_algorithms + "}", "", "$: unknown key \"extra\"", 1},
      {R"({"maps": ["generated:office:1"], "ranges": [5], )", "", "invalid JSON", 1},
      {R"({"maps": ["generated:office:1"], "ranges": [5], )" + ok_algorithms + "}", "--shard 3/2", "--shard: expected I/N", 2},
      {R"({"maps": ["generated:office:1"], "ranges": [5], )" + ok_algorithms + "}", "-j 0", "-j: expected between 1", 2},
      {R"({"maps": ["generated:office:1"], "ranges": [5], )" + ok_algorithms + "}", "--frobnicate", "unrecognised option", 2},
  };
  int i = 0;
  for (const auto& c : cases) {
    const auto config = dir / ("bad" + std::to_string(i) + ".json");
    const auto out = dir / ("out" + std::to_string(i++));
    write(config, c.config);
    const auto r = vigil::test::run_vigil("sweep " + q(config) + " --out " + q(out) + " " + c.args);
    EXPECT_EQ(r.exit_code, c.code) << c.config << " " << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    if (c.code == 1) {
      EXPECT_NE(r.output.find(config.string() + ":"), std::string::npos) << "names the file: " << r.output;
    }
    EXPECT_FALSE(fs::exists(out / "runs.jsonl")) << "ran something: " << c.config;
  }
  write(dir / "a-file", "x");
  const auto not_dir = vigil::test::run_vigil("sweep " + q(kSmoke) + " --out " + q(dir / "a-file"));
  EXPECT_EQ(not_dir.exit_code, 1) << not_dir.output;
  EXPECT_NE(not_dir.output.find("cannot create the output directory"), std::string::npos) << not_dir.output;
  const auto missing = vigil::test::run_vigil("sweep " + q(dir / "absent.json") + " --out " + q(dir / "o"));
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_EQ(vigil::test::run_vigil("sweep").exit_code, 2);
  EXPECT_EQ(vigil::test::run_vigil("merge " + q(dir / "m")).exit_code, 2);
  EXPECT_EQ(vigil::test::run_vigil("merge " + q(dir / "m") + " " + q(dir / "not-a-sweep")).exit_code, 1);
}

TEST(CliSweep, FailingJobsAreRecordedWithTheirErrorAndKept) {
  // A robot radius that leaves no free space (within the bound D/2 = 15.8 m of this map): every
  // job fails while loading, deterministically.
  const auto config = scratch() / "failing.json", out = scratch() / "failing";
  write(config, R"({"maps": ["generated:office:1"], "ranges": [5], "workspace": {"robot_radius": 15},
                    "algorithms": [{"label": "CPP", "planner": "cpp"}], "seeds": 2})");
  auto r = vigil::test::run_vigil("sweep " + q(config) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 jobs run, 2 failed"), std::string::npos) << r.output;
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), 2u);
  for (const auto& [id, rec] : recs) {
    EXPECT_EQ(rec["status"], "failed");
    EXPECT_NE(rec["error"].get<std::string>().find("free space"), std::string::npos) << rec["error"];
    EXPECT_EQ(rec["error_stage"], "load");
    EXPECT_FALSE(rec.contains("guards"));
    EXPECT_EQ(rec["params"]["partition"], "hertel_mehlhorn");  // resolved params even for a failure
  }
  r = vigil::test::run_vigil("sweep " + q(config) + " --out " + q(out) + " --resume -q");
  EXPECT_NE(r.output.find("0 jobs run"), std::string::npos) << r.output;
}

TEST(CliSweep, KeptSolutionsMatchTheirRecords) {
  const auto config = scratch() / "keep.json", out = scratch() / "keep";
  write(config, R"({"maps": ["generated:hall:1"], "ranges": ["inf", 5],
                    "algorithms": [{"label": "CPP", "planner": "cpp"}], "seeds": 1,
                    "outputs": {"keep_solutions": true}})");
  const auto r = vigil::test::run_vigil("sweep " + q(config) + " --out " + q(out) + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto recs = records(out);
  ASSERT_EQ(recs.size(), 2u);
  for (const auto& [id, rec] : recs) {
    ASSERT_TRUE(rec["solution_file"].is_string()) << id;
    const auto solution = json::parse(std::ifstream(out / rec["solution_file"].get<std::string>()));
    EXPECT_EQ(solution["guards"].size(), rec["guards"].get<std::size_t>());
    EXPECT_EQ(solution["tour"]["length"], rec["tour"]["length"]);
    EXPECT_EQ(solution["tour"]["order"].size(), solution["guards"].size());
  }
  EXPECT_TRUE(fs::exists(out / "solutions" / "hall-1_d=5_CPP_seed=1.json"));

  // vigil merge carries the kept solutions over byte for byte, through the atomic writer (no
  // temporary file left beside them).
  const auto merged = scratch() / "keep-merged";
  const auto m = vigil::test::run_vigil("merge " + q(merged) + " " + q(out));
  ASSERT_EQ(m.exit_code, 0) << m.output;
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  for (const auto& [id, rec] : recs) {
    const std::string rel = rec["solution_file"].get<std::string>();
    ASSERT_TRUE(fs::exists(merged / rel)) << id;
    EXPECT_EQ(bytes(merged / rel), bytes(out / rel)) << id;
  }
  for (const auto& entry : fs::directory_iterator(merged / "solutions"))
    EXPECT_EQ(entry.path().filename().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(CliSweep, ShippedConfigsAreValid) {
  // Every configs/*.json; those with file maps need ../shared (generated maps do not).
  const auto shared = vigil::test::shared_dir();
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kRepo / "configs")) {
    if (entry.path().extension() != ".json") continue;
    const auto config = json::parse(std::ifstream(entry.path()));
    bool file_maps = false;
    for (const auto& m : config["maps"]) {
      const std::string spec = m.is_string() ? m.get<std::string>() : m["map"].get<std::string>();
      file_maps = file_maps || spec.rfind("generated:", 0) != 0;
    }
    if (file_maps && !shared) continue;
    const std::string maps = shared ? " --maps-dir " + q(*shared / "maps") : "";
    const auto r = vigil::test::run_vigil("sweep " + q(entry.path()) + maps + " --dry-run");
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ": " << r.output;
    EXPECT_NE(r.output.find("valid"), std::string::npos) << r.output;
    ++checked;
  }
  EXPECT_GE(checked, 2);  // smoke.json and default.json need nothing from ../shared
}

}  // namespace
