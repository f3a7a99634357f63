// `vigil report` in a real browser (ctest label `browser`): headless Chromium loads the report of a
// configs/smoke.json sweep (with outputs.keep_solutions switched on, so that the page also has its
// map drawings), takes a screenshot and dumps the DOM. The screenshot is decoded here
// with a small PNG reader of our own (zlib only, nothing shared with vigil or Cairo) and must not
// be blank; the DOM must hold the tables' captions and the figures, and Chromium's console must stay
// silent. Negative controls prove the checks can fail: a blank page is found blank and a page with
// a deliberate `throw` is found to have a console error. Chromium missing is a failure, not a skip
// (scripts/setup installs the Debian package `chromium`).
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using vigil::test::read_text;
using vigil::test::run_vigil;
using vigil::test::run_vigil_in_shell;

const fs::path kRepo = fs::path(VIGIL_TEST_DATA).parent_path().parent_path();

// One folder per test (ctest runs them in parallel), kept in the build tree after the run: the
// smoke report's screenshot, build/tests/report-browser/SmokeSweepReportRenders/smoke-report.png,
// is the README's picture of the report.
fs::path work_dir() {
  static std::map<std::string, fs::path> dirs;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto& dir = dirs[test];
  if (dir.empty()) {
    dir = fs::current_path() / "report-browser" / test;
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  return dir;
}

std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"}) {
    const auto r = run_vigil_in_shell(std::string("command -v ") + name + " 2>/dev/null");
    if (r.exit_code == 0 && !r.output.empty()) return r.output.substr(0, r.output.find('\n'));
  }
  return "";
}

#define REQUIRE_CHROMIUM(var)           \
  const std::string var = chromium(); \
  ASSERT_FALSE(var.empty()) << "chromium is not installed (Debian package chromium; scripts/setup installs it)"

struct BrowserRun {
  int exit_code = -1;
  std::string stdout_text, stderr_text;
};

// One headless Chromium run on a local page; `mode` is --dump-dom or --screenshot=FILE. As root,
// Chromium needs --no-sandbox. --enable-logging=stderr --v=0 puts the page's console messages
// (and uncaught exceptions) on stderr as lines with "CONSOLE".
BrowserRun browse(const std::string& exe, const fs::path& page, const std::string& mode, const std::string& tag) {
  const fs::path out = work_dir() / (tag + ".out"), err = work_dir() / (tag + ".err");
  const std::string command = "'" + exe + "' --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run " +
                              "--hide-scrollbars --disable-background-networking --disable-component-update --disable-extensions --disable-sync " +
                              "--user-data-dir='" + (work_dir() / ("profile-" + tag)).string() + "' " +
                              "--enable-logging=stderr --v=0 --window-size=1280,2400 " + mode + " 'file://" +
                              fs::absolute(page).string() + "' > '" + out.string() + "' 2> '" + err.string() + "'";
  BrowserRun run;
  run.exit_code = run_vigil_in_shell("timeout 120 " + command).exit_code;
  run.stdout_text = read_text(out);
  run.stderr_text = read_text(err);
  fs::remove_all(work_dir() / ("profile-" + tag));
  return run;
}

// The page's console messages among Chromium's log lines.
std::vector<std::string> console_lines(const std::string& log) {
  std::vector<std::string> lines;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find(":CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos) lines.push_back(line);
  return lines;
}

// A minimal PNG reader (8-bit RGB or RGBA, not interlaced: what Chromium writes): pixels as RGB.
struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint32_t> rgb;  // 0xRRGGBB per pixel
  std::string error;
};

std::uint32_t be32(const unsigned char* p) { return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3]; }

Image read_png(const std::string& bytes) {
  Image image;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (bytes.size() < 8 || !std::equal(signature, signature + 8, data)) return image.error = "not a PNG", image;
  std::size_t pos = 8;
  int depth = 0, colour = 0, interlace = 0;
  std::string idat;
  while (pos + 12 <= bytes.size()) {
    const std::uint32_t length = be32(data + pos);
    const std::string type(bytes, pos + 4, 4);
    if (pos + 12 + length > bytes.size()) return image.error = "truncated chunk " + type, image;
    const unsigned char* body = data + pos + 8;
    if (type == "IHDR") {
      image.width = be32(body), image.height = be32(body + 4);
      depth = body[8], colour = body[9], interlace = body[12];
    } else if (type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(body), length);
    } else if (type == "IEND") {
      break;
    }
    pos += 12 + length;
  }
  if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
    return image.error = "unsupported PNG (depth " + std::to_string(depth) + ", colour type " + std::to_string(colour) + ")", image;
  const std::size_t channels = colour == 6 ? 4 : 3, stride = image.width * channels;
  std::vector<unsigned char> raw((stride + 1) * image.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK || raw_size != raw.size())
    return image.error = "cannot inflate the image data", image;
  std::vector<unsigned char> previous(stride, 0), line(stride);
  image.rgb.reserve(std::size_t(image.width) * image.height);
  for (std::uint32_t y = 0; y < image.height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= channels ? line[i - channels] : 0, b = previous[i], c = i >= channels ? previous[i - channels] : 0;
      int predictor = 0;
      switch (filter) {
        case 0: predictor = 0; break;
        case 1: predictor = a; break;
        case 2: predictor = b; break;
        case 3: predictor = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: return image.error = "bad filter type " + std::to_string(filter), image;
      }
      line[i] = static_cast<unsigned char>(in[i] + predictor);
    }
    for (std::uint32_t x = 0; x < image.width; ++x)
      image.rgb.push_back(std::uint32_t(line[x * channels]) << 16 | std::uint32_t(line[x * channels + 1]) << 8 | line[x * channels + 2]);
    previous.swap(line);
  }
  return image;
}

// Rendered, not blank: many colours (text, tables, charts) and a real share of pixels that are
// not the background (the most common colour).
struct Blankness {
  std::size_t colours = 0;
  double ink = 0;  // fraction of pixels other than the most common colour
  bool blank() const { return colours < 16 || ink < 0.01; }
};
Blankness measure(const Image& image) {
  std::map<std::uint32_t, std::size_t> count;
  for (auto p : image.rgb) ++count[p];
  std::size_t most = 0;
  for (const auto& [c, n] : count) most = std::max(most, n);
  return {count.size(), image.rgb.empty() ? 0.0 : 1.0 - double(most) / image.rgb.size()};
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(ReportBrowser, TheReaderFindsABlankPageBlank) {
  REQUIRE_CHROMIUM(exe);
  const fs::path page = work_dir() / "blank.html";
  std::ofstream(page) << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>blank</title></head><body></body></html>\n";
  const auto run = browse(exe, page, "--screenshot=" + (work_dir() / "blank.png").string(), "blank");
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto image = read_png(read_text(work_dir() / "blank.png"));
  ASSERT_TRUE(image.error.empty()) << image.error;
  EXPECT_EQ(image.width, 1280u);
  EXPECT_TRUE(measure(image).blank()) << measure(image).colours << " colours";
  EXPECT_TRUE(console_lines(run.stderr_text).empty());
}

TEST(ReportBrowser, AThrowingPageIsCaught) {
  REQUIRE_CHROMIUM(exe);
  const fs::path page = work_dir() / "throw.html";
  std::ofstream(page) << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>throw</title></head><body><p>text</p>"
                         "<script>throw new Error('deliberate failure of the negative control');</script></body></html>\n";
  const auto run = browse(exe, page, "--dump-dom", "throw");
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto lines = console_lines(run.stderr_text);
  ASSERT_EQ(lines.size(), 1u) << run.stderr_text;
  EXPECT_NE(lines[0].find("deliberate failure of the negative control"), std::string::npos) << lines[0];
}

TEST(ReportBrowser, SmokeSweepReportRenders) {
  VIGIL_REQUIRE_EXE();
  REQUIRE_CHROMIUM(exe);
  const fs::path sweep = work_dir() / "smoke", config = work_dir() / "smoke-keep.json";
  auto smoke = nlohmann::json::parse(read_text(kRepo / "configs" / "smoke.json"));
  smoke["outputs"]["keep_solutions"] = true;
  std::ofstream(config) << smoke.dump(2) << "\n";
  auto r = run_vigil("sweep '" + config.string() + "' --out '" + sweep.string() + "' -j 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_vigil("report '" + sweep.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path page = sweep / "report" / "index.html";
  const std::string html = read_text(page);
  ASSERT_FALSE(html.empty());
  // Deterministic with its drawings too: the same folder again gives the same bytes.
  r = run_vigil("report '" + sweep.string() + "' --out '" + (work_dir() / "again.html").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(html, read_text(work_dir() / "again.html"));
  // Each drawing's caption names the guards its record counts (runs.jsonl read here, not by vigil).
  std::ifstream runs(sweep / "runs.jsonl");
  int captions = 0;
  for (std::string line; std::getline(runs, line);) {
    const auto rec = nlohmann::json::parse(line);
    if (rec["range"] != 5 || rec["seed"] != 1) continue;
    const std::string caption = rec["map_label"].get<std::string>() + ", " + rec["algorithm"].get<std::string>() + " (seed 1): " +
                                std::to_string(rec["guards"].get<int>()) + " guards, d = 5 m";
    EXPECT_NE(html.find("<figcaption>" + caption), std::string::npos) << caption;
    ++captions;
  }
  EXPECT_EQ(captions, 14);
  // Self-contained: nothing the browser would fetch from elsewhere.
  for (const char* external : {"src=\"http", "href=\"http", "src=\"//", "<link", "@import", "url("})
    EXPECT_EQ(html.find(external), std::string::npos) << external;

  const fs::path png = work_dir() / "smoke-report.png";
  auto shot = browse(exe, page, "--screenshot=" + png.string(), "shot");
  ASSERT_EQ(shot.exit_code, 0) << shot.stderr_text;
  const auto image = read_png(read_text(png));
  ASSERT_TRUE(image.error.empty()) << image.error;
  EXPECT_EQ(image.width, 1280u);
  EXPECT_EQ(image.height, 2400u);
  const auto b = measure(image);
  EXPECT_FALSE(b.blank()) << b.colours << " colours, " << b.ink << " ink";
  EXPECT_TRUE(console_lines(shot.stderr_text).empty()) << shot.stderr_text;

  const auto dom = browse(exe, page, "--dump-dom", "dom");
  ASSERT_EQ(dom.exit_code, 0) << dom.stderr_text;
  EXPECT_TRUE(console_lines(dom.stderr_text).empty()) << dom.stderr_text;
  const std::string& d = dom.stdout_text;
  for (const char* caption : {"Failed jobs", "Appendix B (Figs. 11-14): guards and tour length", "Table 3: RDS samples, ratios against m = 1",
                              "Table 5: GR and LR per range (RDS, BP)", "Table 6: overall GR and LR",
                              "Table 7: %coverage under position disturbance", "Table 8: %coverage with a reduced range",
                              "Table 2: map properties", "Table 3: RDS guards and length ratio against m = 1",
                              "Table 5: GR and LR per visibility range", "Table 7: coverage under position disturbance",
                              "Table 8: coverage with the visibility range reduced to f·d",
                              "Tables 9-11: guards and tour length on hall-1 (means over runs)",
                              "Tables 9-11: guards and tour length on office-1 (means over runs)",
                              "Instances without a CPP reference (no GR/LR)",
                              "Fig. 10 data: computing time against the number of guards"})
    EXPECT_NE(d.find(std::string("<caption>") + caption + "</caption>"), std::string::npos) << caption;
  EXPECT_EQ(count_of(d, "<caption>"), 17u);
  // Figures, each an <img> of an SVG document: Fig. 8 GR and LR, Fig. 10, and per map (hall-1,
  // office-1) one drawing per algorithm (7) at the smaller range, d = 5 m.
  EXPECT_EQ(count_of(d, "<img alt="), 3u + 2 * 7);
  EXPECT_EQ(count_of(d, "src=\"data:image/svg+xml;base64,"), 3u + 2 * 7);
  for (const char* id : {"fig8-gr", "fig8-lr", "fig10", "map-hall-1-CPP", "map-office-1-BP-notopt", "map-office-1-RDS-m1"})
    EXPECT_NE(d.find(std::string("<figure id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_EQ(count_of(d, "data-range=\"5\"><img"), 2u * 7);
  // The script ran: it shows the filter form, which the page itself hides (JavaScript off).
  EXPECT_NE(html.find("<form id=\"filter\" hidden>"), std::string::npos);
  EXPECT_NE(d.find("<form id=\"filter\">"), std::string::npos);
  EXPECT_EQ(d.find("<form id=\"filter\" hidden"), std::string::npos);
}

// The filter and the sorting, driven in the browser by a script appended to a copy of the smoke
// report: choosing map hall-1 hides every row and per-map table of office-1, and a click on the
// guards heading of the Fig. 10 data sorts its rows up, a second click down. Without JavaScript
// nothing is hidden: the page itself hides only the filter form.
TEST(ReportBrowser, FilterAndSortWorkAndNothingIsHiddenWithoutScript) {
  VIGIL_REQUIRE_EXE();
  REQUIRE_CHROMIUM(exe);
  const fs::path sweep = work_dir() / "smoke";
  auto r = run_vigil("sweep '" + (kRepo / "configs" / "smoke.json").string() + "' --out '" + sweep.string() + "' -j 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_vigil("report '" + sweep.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string html = read_text(sweep / "report" / "index.html");
  EXPECT_EQ(count_of(html, " hidden"), 1u);
  EXPECT_NE(html.find("<form id=\"filter\" hidden>"), std::string::npos);
  const std::string probe = R"(<script>
var f = document.getElementById('filter');
f.elements['map'].value = 'hall-1';
f.dispatchEvent(new Event('change'));
var shown = 0, wrong = 0;
document.querySelectorAll('tr[data-map]').forEach(function (tr) {
  if (tr.hidden || tr.closest('[hidden]')) return;
  shown++;
  if (tr.getAttribute('data-map') !== 'hall-1') wrong++;
});
var hiddenTables = document.querySelectorAll('section[data-map="office-1"][hidden]').length;
var table = document.querySelector('#fig10_time_vs_guards table');
var heading = table.tHead.rows[0].cells[5];
function guards() { return Array.from(table.tBodies[0].rows).map(function (row) { return parseFloat(row.cells[5].textContent); }); }
heading.click();
var up = guards().every(function (x, i, a) { return i === 0 || a[i - 1] <= x; });
heading.click();
var down = guards().every(function (x, i, a) { return i === 0 || a[i - 1] >= x; });
document.body.setAttribute('data-probe', [shown, wrong, hiddenTables, up, down, guards().length].join(' '));
</script>
)";
  const auto at = html.rfind("</body>");
  ASSERT_NE(at, std::string::npos);
  html.insert(at, probe);
  const fs::path page = work_dir() / "probe.html";
  std::ofstream(page) << html;
  const auto dom = browse(exe, page, "--dump-dom", "probe");
  ASSERT_EQ(dom.exit_code, 0) << dom.stderr_text;
  EXPECT_TRUE(console_lines(dom.stderr_text).empty()) << dom.stderr_text;
  const auto p = dom.stdout_text.find("data-probe=\"");
  ASSERT_NE(p, std::string::npos);
  std::istringstream result(dom.stdout_text.substr(p + 12, dom.stdout_text.find('"', p + 12) - p - 12));
  int shown = -1, wrong = -1, hidden_tables = -1, rows = -1;
  std::string up, down;
  result >> shown >> wrong >> hidden_tables >> up >> down >> rows;
  EXPECT_GT(shown, 0);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(hidden_tables, 1);  // Tables 9-11 on office-1
  EXPECT_EQ(up, "true");
  EXPECT_EQ(down, "true");
  EXPECT_EQ(rows, 48);  // every ok record has a row in the Fig. 10 data
}

// The reports of real result folders (VIGIL_REPORT_RESULTS: sweep folders separated by ':', e.g.
// the results of configs/default.json and configs/appendix-b.json, which .ci/run sweeps first).
// Each page is written beside the test (--out), never into the folder, so read-only results work.
TEST(ReportBrowser, ResultFoldersRender) {
  VIGIL_REQUIRE_EXE();
  REQUIRE_CHROMIUM(exe);
  const char* env = std::getenv("VIGIL_REPORT_RESULTS");
  if (env == nullptr || *env == '\0') GTEST_SKIP() << "VIGIL_REPORT_RESULTS is unset: no result folders to check";
  std::istringstream list(env);
  int checked = 0;
  for (std::string folder; std::getline(list, folder, ':');) {
    if (folder.empty()) continue;
    const std::string name = fs::path(folder).filename().string();
    SCOPED_TRACE(folder);
    const fs::path page = work_dir() / (name + ".html"), png = work_dir() / (name + ".png");
    const auto r = run_vigil("report '" + folder + "' --out '" + page.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto shot = browse(exe, page, "--screenshot=" + png.string(), name + "-shot");
    ASSERT_EQ(shot.exit_code, 0) << shot.stderr_text;
    const auto image = read_png(read_text(png));
    ASSERT_TRUE(image.error.empty()) << image.error;
    const auto b = measure(image);
    EXPECT_FALSE(b.blank()) << b.colours << " colours, " << b.ink << " ink";
    EXPECT_TRUE(console_lines(shot.stderr_text).empty()) << shot.stderr_text;
    const auto dom = browse(exe, page, "--dump-dom", name + "-dom");
    ASSERT_EQ(dom.exit_code, 0) << dom.stderr_text;
    EXPECT_TRUE(console_lines(dom.stderr_text).empty()) << dom.stderr_text;
    for (const char* caption : {"Failed jobs", "Table 2: map properties", "Table 5: GR and LR per visibility range",
                                "Table 6: overall GR and LR", "Table 6: overall GR and LR"})
      EXPECT_NE(dom.stdout_text.find(std::string("<caption>") + caption + "</caption>"), std::string::npos) << caption;
    EXPECT_GE(count_of(dom.stdout_text, "src=\"data:image/svg+xml;base64,"), 3u);
    EXPECT_NE(dom.stdout_text.find("<form id=\"filter\">"), std::string::npos);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
