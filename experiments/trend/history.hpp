// Benchmark history (issue 13 §2): one JSON line per benchmark per recorded run in
// experiments/bench/history/<suite>.jsonl, read back with file:line errors, and the rule that
// flags a regression only beyond the noise band of a benchmark's last recorded entries.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vigil::experiments::trend {

// One benchmark of one recorded run. Times are CPU seconds per iteration over the repetitions.
struct Entry {
  std::string benchmark;    // Google Benchmark name, e.g. "chained_lk/eil51/iterations:3"
  std::string commit;       // short sha of the measured tree
  std::string commit_date;  // its committer date (ISO 8601)
  std::string tree;         // "clean" or "dirty" (tracked files edited)
  std::string date;         // when its suite started (UTC, ISO 8601)
  std::string machine;      // CPU count and model, kernel
  std::string subset;       // "quick" (scripts/bench --quick) or "full"
  double load_start = 0, load_end = 0;  // 1-minute load average at the suite's start and end
  double median_s = 0;      // median over the repetitions
  double mad_s = 0;         // median absolute deviation from it (unscaled)
  double min_s = 0, max_s = 0;
  int repetitions = 0;
};

// The history of one suite: its entries in file order (the order they were recorded).
struct History {
  std::string suite;  // the file name without .jsonl, e.g. "bm_tsp"
  std::vector<Entry> entries;
};

// One line, no newline: a JSON object with exactly the fields above, keys in sorted order, so that
// the same run always gives the same bytes.
std::string format_entry(const Entry& entry);
// Parses one line; throws InputError(file, line, what is wrong) for anything but an object with
// exactly those fields, of those types, with 0 < min <= median <= max, mad >= 0, repetitions >= 1.
Entry parse_entry(std::string_view text, const std::string& file, int line);
// A whole history file (one entry per line; an empty line is malformed). A missing file is an
// InputError too; read_history_dir skips nothing: every *.jsonl in the folder, sorted by name.
History read_history(const std::filesystem::path& file);
std::vector<History> read_history_dir(const std::filesystem::path& dir);

// The output folder of one scripts/bench run (run.json and one bm_<suite>.json per suite) as
// entries, per suite in name order, benchmarks sorted by name. Benchmarks that reported an error are left out
// and named in `skipped`. Throws InputError naming the file for anything it cannot read.
std::vector<History> read_run(const std::filesystem::path& dir, std::vector<std::string>* skipped = nullptr);

// Appends the run's entries to DIR/<suite>.jsonl (created if absent). Every existing file is read
// first (a malformed one is refused, nothing is written) and a run already recorded (same
// benchmark, commit and date) is refused; each file is rewritten atomically. Returns the number of
// lines appended.
std::size_t append_run(const std::filesystem::path& history_dir, const std::vector<History>& run);

double median(std::vector<double> values);
// Median absolute deviation from the median (unscaled); 0 for fewer than two values.
double mad(const std::vector<double>& values);

// The regression rule. For a benchmark's newest value x and the medians of its previous
// `window` entries of the same subset (fewer if fewer exist):
//   centre = median of those medians,  half = max(c * 1.4826 * MAD, floor * centre)
//   REGRESSION if x > centre + half and x is above every one of those medians,
//   faster if x < centre - half and x is below every one of them, else ok;
//   "too few entries" when fewer than `min_entries` previous entries exist.
// 1.4826 * MAD estimates the standard deviation of normal noise, and unlike it ignores one or two
// wild runs in a window of five; the floor keeps a window that happened to be quiet from turning a
// few per cent into a flag; and a level the window has already shown is not new: timings on the
// shared machine split into two levels (the MAD of 1, 2, 1, 2, 1 is 0). The price: one wild run in
// the window hides a smaller regression until it leaves the window. experiments/bench/history/
// README.md gives the numbers behind each choice.
struct Rule {
  std::size_t window = 5;
  std::size_t min_entries = 3;
  double c = 3.0;
  double floor = 0.10;
};

enum class Verdict { ok, regression, faster, too_few };
const char* verdict_name(Verdict v);  // "ok", "REGRESSION", "faster", "too few entries"

struct Check {
  Verdict verdict = Verdict::too_few;
  std::size_t previous = 0;  // entries the band was made of
  double value = 0;          // the newest median (s)
  double centre = 0, half = 0;  // the band (s); 0 when too few
};
Check check(const std::vector<double>& previous_medians, double value, const Rule& rule = {});

// The check of a benchmark's newest entry in `history` against its earlier ones of the same subset.
struct BenchmarkCheck {
  std::string benchmark;
  std::string commit;  // of the newest entry
  Check check;
};
std::vector<BenchmarkCheck> check_history(const History& history, const Rule& rule = {});
// The same check for every entry against the ones before it, in file order: how the rule would have
// judged each recorded run (what `vigil bench trend --every` counts).
std::vector<BenchmarkCheck> check_every_entry(const History& history, const Rule& rule = {});

}  // namespace vigil::experiments::trend
