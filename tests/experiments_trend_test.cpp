// experiments/trend and `vigil bench`: the regression rule on hand-made histories (bands worked out
// by hand in the comments), the history reader's file:line refusals, `vigil bench record` on a
// hand-made Google Benchmark run, and the trend chart's SVG counted by its series' stroke width.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/input_error.hpp"
#include "experiments/trend/history.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vigil::experiments::trend;
using vigil::test::read_text;
using vigil::test::run_vigil;

// One history line as a person would write it (not through format_entry).
std::string line(const std::string& benchmark, const std::string& commit, double median, const std::string& subset = "quick",
                 const std::string& date = "") {
  const std::string d = date.empty() ? "2026-12-16T00:00:00Z-" + commit : date;
  return "{\"benchmark\":\"" + benchmark + "\",\"commit\":\"" + commit + "\",\"commit_date\":\"2026-12-01T00:00:00+00:00\",\"date\":\"" + d +
         "\",\"load_end\":2.5,\"load_start\":1.5,\"machine\":\"2 x test cpu\",\"mad_s\":0.0,\"max_s\":" + std::to_string(median * 1.1) +
         ",\"median_s\":" + std::to_string(median) + ",\"min_s\":" + std::to_string(median * 0.9) + ",\"repetitions\":5,\"subset\":\"" +
         subset + "\",\"tree\":\"clean\"}";
}

// "c3" and the like, built by appending (GCC 12 warns falsely about a literal + std::to_string).
std::string name(const char* prefix, int i) {
  std::string out = prefix;
  out += std::to_string(i);
  return out;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

TEST(TrendRule, StepBeyondTheBandIsFlagged) {
  // Window 1.00 1.02 0.98 1.01 0.99: median 1.00, deviations .00 .02 .02 .01 .01 -> MAD 0.01,
  // 3 x 1.4826 x 0.01 = 0.044 < the 10 % floor, so the band is 1.00 +- 0.10.
  const std::vector<double> window = {1.00, 1.02, 0.98, 1.01, 0.99};
  auto c = check(window, 1.25);
  EXPECT_EQ(c.verdict, Verdict::regression);
  EXPECT_NEAR(c.centre, 1.00, 1e-12);
  EXPECT_NEAR(c.half, 0.10, 1e-12);
  EXPECT_EQ(c.previous, 5u);
  EXPECT_EQ(check(window, 1.09).verdict, Verdict::ok);
  EXPECT_EQ(check(window, 0.80).verdict, Verdict::faster);
}

TEST(TrendRule, NoiseInsideTheBandIsNotFlagged) {
  // A noisy window 1.0 1.3 0.8 1.2 0.9: median 1.0, deviations 0 .3 .2 .2 .1 -> MAD 0.2,
  // half = 3 x 1.4826 x 0.2 = 0.88956: 1.6 and 0.3 are inside, 1.9 is not.
  const std::vector<double> window = {1.0, 1.3, 0.8, 1.2, 0.9};
  EXPECT_NEAR(check(window, 1.6).half, 0.88956, 1e-9);
  EXPECT_EQ(check(window, 1.6).verdict, Verdict::ok);
  EXPECT_EQ(check(window, 0.3).verdict, Verdict::ok);
  EXPECT_EQ(check(window, 1.9).verdict, Verdict::regression);
  // One wild run in the window barely moves the band (the median and the MAD ignore it: deviations
  // 0 .01 8 .01 0 -> MAD 0.01, so the floor's 0.10), but a value below that run is a level seen before.
  EXPECT_NEAR(check({1.0, 1.01, 9.0, 0.99, 1.0}, 1.2).half, 0.10, 1e-12);
  EXPECT_EQ(check({1.0, 1.01, 9.0, 0.99, 1.0}, 1.2).verdict, Verdict::ok);
  EXPECT_EQ(check({1.0, 1.01, 9.0, 0.99, 1.0}, 9.5).verdict, Verdict::regression);
  // Two levels (1, 2, 1, 2, 1: MAD 0, band 1 +- 0.1): 2 again is not new, 2.5 is.
  EXPECT_EQ(check({1, 2, 1, 2, 1}, 2.0).verdict, Verdict::ok);
  EXPECT_EQ(check({1, 2, 1, 2, 1}, 2.5).verdict, Verdict::regression);
  EXPECT_EQ(check({2, 1, 2, 1, 2}, 1.0).verdict, Verdict::ok);
  EXPECT_EQ(check({2, 1, 2, 1, 2}, 0.9).verdict, Verdict::faster);
}

TEST(TrendRule, OnlyTheLastEntriesCountAndTooFewSaysSo) {
  // An old level of 10 before a deliberate speed-up to 1: the window is the last five, all near 1.
  EXPECT_EQ(check({10, 10, 10, 1.0, 1.0, 1.02, 0.98, 1.0}, 1.05).verdict, Verdict::ok);
  EXPECT_NEAR(check({10, 10, 10, 1.0, 1.0, 1.02, 0.98, 1.0}, 1.05).centre, 1.0, 1e-12);
  const auto few = check({1.0, 1.0}, 5.0);
  EXPECT_EQ(few.verdict, Verdict::too_few);
  EXPECT_EQ(few.previous, 2u);
  EXPECT_STREQ(verdict_name(few.verdict), "too few entries");
  EXPECT_EQ(check({}, 1.0).verdict, Verdict::too_few);
  EXPECT_EQ(check({1.0, 1.0, 1.0}, 1.5).verdict, Verdict::regression);  // three are enough
}

TEST(TrendRule, HistoryChecksTheNewestEntryOfEachBenchmarkWithinItsSubset) {
  History h{"bm_x", {}};
  for (int i = 0; i < 5; ++i) h.entries.push_back(parse_entry(line("a", name("c", i), 1.0), "t", 1));
  for (int i = 0; i < 5; ++i) h.entries.push_back(parse_entry(line("b", name("c", i), 2.0), "t", 1));
  // Full-subset entries of "b" (a different min_time) are not part of its quick band.
  for (int i = 0; i < 5; ++i) h.entries.push_back(parse_entry(line("b", name("f", i), 9.0, "full"), "t", 1));
  h.entries.push_back(parse_entry(line("a", "new", 1.5), "t", 1));
  h.entries.push_back(parse_entry(line("b", "new", 2.1), "t", 1));
  // Every entry judged against the ones before it: "a" from its fourth entry on, its last a regression.
  const auto every = check_every_entry(h);
  ASSERT_EQ(every.size(), h.entries.size());
  EXPECT_EQ(every[2].check.verdict, Verdict::too_few);
  EXPECT_EQ(every[3].check.verdict, Verdict::ok);
  EXPECT_EQ(every[15].benchmark, "a");
  EXPECT_EQ(every[15].check.verdict, Verdict::regression);
  EXPECT_EQ(every[10].check.verdict, Verdict::too_few);  // the first "full" entry of "b"
  const auto checks = check_history(h);
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].benchmark, "a");
  EXPECT_EQ(checks[0].commit, "new");
  EXPECT_EQ(checks[0].check.verdict, Verdict::regression);
  EXPECT_EQ(checks[1].check.verdict, Verdict::ok);
  EXPECT_NEAR(checks[1].check.centre, 2.0, 1e-12);
}

class TrendFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vigil_trend_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The InputError message of reading `text` as a history file.
  std::string refusal(const std::string& text) {
    write(dir_ / "bm_x.jsonl", text);
    try {
      read_history(dir_ / "bm_x.jsonl");
    } catch (const vigil::InputError& e) {
      return e.what();
    }
    return "accepted";
  }
  fs::path dir_;
};

TEST_F(TrendFiles, MalformedLinesAreRefusedWithFileAndLine) {
  const std::string file = (dir_ / "bm_x.jsonl").string();
  const std::string good = line("a", "c1", 1.0) + "\n";
  EXPECT_EQ(refusal(good + "{not json\n"), refusal(good + "{not json\n"));
  EXPECT_EQ(refusal(good + "{not json\n").rfind(file + ":2: not JSON", 0), 0u) << refusal(good + "{not json\n");
  EXPECT_EQ(refusal(good + "\n" + good).rfind(file + ":2: empty line", 0), 0u);
  std::string missing = line("a", "c2", 1.0);
  missing.replace(missing.find("\"repetitions\":5,"), std::string("\"repetitions\":5,").size(), "");
  EXPECT_EQ(refusal(good + good + missing + "\n"), file + ":3: missing \"repetitions\"");
  std::string unknown = line("a", "c2", 1.0);
  unknown.insert(1, "\"colour\":\"red\",");
  EXPECT_EQ(refusal(unknown), file + ":1: unknown field \"colour\"");
  std::string inverted = line("a", "c2", 1.0);
  inverted.replace(inverted.find("\"min_s\":"), 8, "\"min_s\":5");  // min 50.9 above the median
  EXPECT_EQ(refusal(inverted), file + ":1: times: expected 0 < min_s <= median_s <= max_s");
  std::string subset = line("a", "c2", 1.0, "medium");
  EXPECT_EQ(refusal(good + subset), file + ":2: \"subset\": expected \"quick\" or \"full\", got \"medium\"");
  EXPECT_EQ(refusal("[1,2]"), file + ":1: expected a JSON object");
  // A good file, with or without a final newline.
  EXPECT_EQ(refusal(good + good), "accepted");
  EXPECT_EQ(refusal(good + line("a", "c3", 2.0)), "accepted");
}

TEST_F(TrendFiles, EntryLinesHaveSortedKeysAndReadBack) {
  const Entry e = parse_entry(line("visibility/dense/d=2", "abc1234", 2.5e-6), "t", 1);
  const std::string text = format_entry(e);
  // The keys in sorted order, found in the text itself.
  const char* keys[] = {"benchmark", "commit", "commit_date", "date", "load_end", "load_start", "machine",
                        "mad_s", "max_s", "median_s", "min_s", "repetitions", "subset", "tree"};
  std::size_t at = 0;
  for (const char* k : keys) {
    const auto p = text.find(std::string("\"") + k + "\":");
    ASSERT_NE(p, std::string::npos) << k;
    EXPECT_GE(p, at) << k;
    at = p;
  }
  const Entry back = parse_entry(text, "t", 1);
  EXPECT_EQ(back.benchmark, "visibility/dense/d=2");
  EXPECT_EQ(back.median_s, e.median_s);
  EXPECT_EQ(format_entry(back), text);
}

// A run folder as scripts/bench writes it: run.json and one Google Benchmark file, with three
// repetitions of 3, 1 and 2 us (median 2 us, MAD 1 us), an aggregate row that must be ignored, and
// counters Google Benchmark writes as bare NaN and -Infinity (not JSON, but what it emits).
void write_run(const fs::path& run, const std::string& date) {
  fs::create_directories(run);
  write(run / "run.json",
        "{\"commit\":\"abc1234\",\"commit_date\":\"2026-12-16T20:04:46+00:00\",\"machine\":\"2 x test\",\"metric\":\"cpu\","
        "\"subset\":\"quick\",\"tree\":\"clean\",\"suites\":{\"bm_x\":{\"date\":\"" + date + "\",\"load_end\":3.5,\"load_start\":1.25}}}");
  write(run / "bm_x.json",
        "{\"context\":{},\"benchmarks\":["
        "{\"name\":\"q/1\",\"run_name\":\"q/1\",\"run_type\":\"iteration\",\"cpu_time\":3.0,\"real_time\":3.0,\"time_unit\":\"us\",\"gap\": NaN},"
        "{\"name\":\"q/1\",\"run_name\":\"q/1\",\"run_type\":\"iteration\",\"cpu_time\":1.0,\"real_time\":1.0,\"time_unit\":\"us\",\"low\":-Infinity},"
        "{\"name\":\"q/1_median\",\"run_name\":\"q/1\",\"run_type\":\"aggregate\",\"aggregate_name\":\"median\",\"cpu_time\":99,\"real_time\":99,\"time_unit\":\"us\"},"
        "{\"name\":\"q/1\",\"run_name\":\"q/1\",\"run_type\":\"iteration\",\"cpu_time\":2.0,\"real_time\":2.0,\"time_unit\":\"us\"},"
        "{\"name\":\"broken\",\"run_name\":\"broken\",\"run_type\":\"iteration\",\"error_occurred\":true,\"error_message\":\"no map\"}]}");
}

TEST_F(TrendFiles, RecordAppendsOneLinePerBenchmarkAndRefusesTheSameRunTwice) {
  VIGIL_REQUIRE_EXE();
  fs::create_directories(dir_ / "history");
  write_run(dir_ / "run", "2026-12-16T21:00:00Z");
  auto r = run_vigil("bench record --history " + (dir_ / "history").string() + " " + (dir_ / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("broken: no map"), std::string::npos) << r.output;
  const std::string text = read_text(dir_ / "history" / "bm_x.jsonl");
  EXPECT_EQ(count(text, "\n"), 1u) << text;
  const Entry e = parse_entry(text.substr(0, text.size() - 1), "h", 1);
  EXPECT_EQ(e.benchmark, "q/1");
  EXPECT_NEAR(e.median_s, 2e-6, 1e-18);
  EXPECT_NEAR(e.mad_s, 1e-6, 1e-18);
  EXPECT_NEAR(e.min_s, 1e-6, 1e-18);
  EXPECT_NEAR(e.max_s, 3e-6, 1e-18);
  EXPECT_EQ(e.repetitions, 3);
  EXPECT_EQ(e.load_start, 1.25);
  EXPECT_EQ(e.load_end, 3.5);
  EXPECT_EQ(e.commit, "abc1234");
  r = run_vigil("bench record --history " + (dir_ / "history").string() + " " + (dir_ / "run").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bm_x.jsonl:1: this run (abc1234, 2026-12-16T21:00:00Z) is already recorded"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir_ / "history" / "bm_x.jsonl"), text);
  // A malformed history file is refused before anything is appended.
  write(dir_ / "history" / "bm_x.jsonl", text + "garbage\n");
  write_run(dir_ / "run2", "2026-12-16T22:00:00Z");
  r = run_vigil("bench record --history " + (dir_ / "history").string() + " " + (dir_ / "run2").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bm_x.jsonl:2: not JSON"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir_ / "history" / "bm_x.jsonl"), text + "garbage\n");
}

TEST_F(TrendFiles, TrendDrawsOneSeriesPerBenchmarkAndFlagsTheStep) {
  VIGIL_REQUIRE_EXE();
  fs::create_directories(dir_ / "history");
  std::string text;
  const double noise[] = {1.0, 1.03, 0.97, 1.01, 0.99, 1.02};
  for (int run = 0; run < 6; ++run) {
    const std::string commit = name("c", run);
    text += line("steady/1", commit, 2e-3 * noise[run]) + "\n";
    text += line("noisy/2", commit, 5e-6 * (run % 2 ? 1.3 : 0.8)) + "\n";
    // A step up at the newest run: 40 % slower than a steady history.
    text += line("step/3", commit, 1e-1 * (run == 5 ? 1.4 : noise[run])) + "\n";
  }
  write(dir_ / "history" / "bm_x.jsonl", text);
  write(dir_ / "history" / "bm_y.jsonl", line("lonely", "c0", 1.0) + "\n" + line("lonely", "c1", 1.0) + "\n");
  const auto r = run_vigil("bench trend --history " + (dir_ / "history").string() + " --out " + (dir_ / "charts").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto row = [&](const std::string& name) {
    const auto p = r.output.find("  " + name + " ");
    return p == std::string::npos ? std::string() : r.output.substr(p, r.output.find('\n', p) - p);
  };
  EXPECT_NE(row("step/3").find("REGRESSION"), std::string::npos) << r.output;
  EXPECT_NE(row("steady/1").find(" ok"), std::string::npos) << r.output;
  EXPECT_NE(row("noisy/2").find(" ok"), std::string::npos) << r.output;
  EXPECT_NE(row("lonely").find("too few entries (1 of 3)"), std::string::npos) << r.output;
  const std::string svg = read_text(dir_ / "charts" / "bm_x.svg");
  ASSERT_NE(svg.find("<svg"), std::string::npos);
  // Cairo writes each stroked series line with the series width and nothing else has it.
  EXPECT_EQ(count(svg, "stroke-width:1.75"), 3u);
  EXPECT_EQ(count(read_text(dir_ / "charts" / "bm_y.svg"), "stroke-width:1.75"), 1u);
  EXPECT_GT(fs::file_size(dir_ / "charts" / "bm_x.png"), 1000u);
  EXPECT_EQ(read_text(dir_ / "charts" / "bm_x.png").substr(1, 3), "PNG");
  const std::string page = read_text(dir_ / "charts" / "index.html");
  EXPECT_NE(page.find("<img src=\"bm_x.png\""), std::string::npos);
  EXPECT_NE(page.find("<img src=\"bm_y.png\""), std::string::npos);
  // The same history gives the same bytes.
  const auto again = run_vigil("bench trend --history " + (dir_ / "history").string() + " --out " + (dir_ / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_text(dir_ / "again" / "bm_x.svg"), svg);
}

TEST_F(TrendFiles, TrendAgainstAFreshRunAndItsErrors) {
  VIGIL_REQUIRE_EXE();
  fs::create_directories(dir_ / "history");
  std::string text;
  for (int run = 0; run < 4; ++run) text += line("q/1", name("c", run), 1e-6) + "\n";
  write(dir_ / "history" / "bm_x.jsonl", text);
  write_run(dir_ / "run", "2026-12-16T21:00:00Z");  // q/1 at 2 us: twice the history's 1 us
  auto r = run_vigil("bench trend --history " + (dir_ / "history").string() + " --against " + (dir_ / "run").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;  // informational: a regression is not a failure
  EXPECT_NE(r.output.find("REGRESSION"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("abc1234"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir_ / "history" / "bm_x.jsonl"), text);  // nothing appended
  write(dir_ / "history" / "bm_x.jsonl", text + "{}\n");
  r = run_vigil("bench trend --history " + (dir_ / "history").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bm_x.jsonl:5: missing \"benchmark\""), std::string::npos) << r.output;
  r = run_vigil("bench trend");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_vigil("bench frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_vigil("bench trend --history " + (dir_ / "nowhere").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
}

// scripts/bench end to end on a stand-in suite: a shell script that answers like a Google Benchmark
// executable (writes its --benchmark_out file; 4, 6 and 5 ms), so that run.json and --record are
// checked without timing anything.
TEST_F(TrendFiles, ScriptsBenchWritesRunJsonAndRecords) {
  VIGIL_REQUIRE_EXE();
  const fs::path repo = fs::path(VIGIL_TEST_DATA).parent_path().parent_path();
  fs::create_directories(dir_ / "build" / "experiments" / "bench");
  fs::create_directories(dir_ / "history");
  const fs::path fake = dir_ / "build" / "experiments" / "bench" / "bm_fake";
  write(fake,
        "#!/bin/sh\nfor a in \"$@\"; do case \"$a\" in --benchmark_out=*) out=\"${a#--benchmark_out=}\";; esac; done\n"
        "printf '%s' '{\"context\":{},\"benchmarks\":["
        "{\"name\":\"f/1\",\"run_name\":\"f/1\",\"run_type\":\"iteration\",\"cpu_time\":4,\"real_time\":4,\"time_unit\":\"ms\"},"
        "{\"name\":\"f/1\",\"run_name\":\"f/1\",\"run_type\":\"iteration\",\"cpu_time\":6,\"real_time\":6,\"time_unit\":\"ms\"},"
        "{\"name\":\"f/1\",\"run_name\":\"f/1\",\"run_type\":\"iteration\",\"cpu_time\":5,\"real_time\":5,\"time_unit\":\"ms\"}]}' > \"$out\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const std::string command = "VIGIL=" + std::string(VIGIL_EXE) + " " + (repo / "scripts" / "bench").string() + " --quick --record --history " +
                              (dir_ / "history").string() + " --out " + (dir_ / "out").string() + " --source " + repo.string() + " " +
                              (dir_ / "build").string() + " 2>&1";
  const auto r = vigil::test::run_vigil_in_shell(command);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string run = read_text(dir_ / "out" / "run.json");
  EXPECT_NE(run.find("\"subset\": \"quick\""), std::string::npos) << run;
  EXPECT_NE(run.find("\"bm_fake\""), std::string::npos) << run;
  EXPECT_NE(run.find("\"load_start\""), std::string::npos) << run;
  const std::string text = read_text(dir_ / "history" / "bm_fake.jsonl");
  ASSERT_EQ(count(text, "\n"), 1u) << text;
  const Entry e = parse_entry(text.substr(0, text.size() - 1), "h", 1);
  EXPECT_EQ(e.benchmark, "f/1");
  EXPECT_NEAR(e.median_s, 5e-3, 1e-15);
  EXPECT_NEAR(e.min_s, 4e-3, 1e-15);
  EXPECT_NEAR(e.max_s, 6e-3, 1e-15);
  EXPECT_EQ(e.repetitions, 3);
  EXPECT_EQ(e.subset, "quick");
  EXPECT_EQ(e.commit.size(), 7u);  // git rev-parse --short=7 of the source checkout
  EXPECT_FALSE(e.machine.empty());
}

}  // namespace
