// vigil draw end to end: a planned solution on a generated map drawn as PNG, SVG and PDF (format
// by extension), one guard marker per guard, byte-identical SVG for identical input, and the
// error exits.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/draw/draw.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using vigil::test::run_vigil;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::uint32_t big_endian(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

// Cairo writes an SVG fill colour as percentages: kGuardFill (0.8, 0, 0) -> "rgb(80%,0%,0%)".
std::string guard_fill() {
  const auto& c = vigil::experiments::draw::kGuardFill;
  auto pct = [](double v) { return std::to_string(static_cast<int>(std::lround(v * 100))) + "%"; };
  return "fill:rgb(" + pct(c.r) + "," + pct(c.g) + "," + pct(c.b) + ")";
}

class Draw : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("vigil_cli_draw_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const auto r = run_vigil("plan generated:office:1 --algorithm rds --range 5 -o " + (dir_ / "sol.json").string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto solution = nlohmann::json::parse(vigil::test::read_text(dir_ / "sol.json"));
    guards_ = solution["guards"].size();
    ASSERT_GT(guards_, 1u);
    ASSERT_TRUE(solution["tour"]["path"].is_array());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string draw(const std::string& out, const std::string& flags = "") {
    const auto r = run_vigil("draw generated:office:1 --solution " + (dir_ / "sol.json").string() + " " + flags + " -o " +
                             (dir_ / out).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return vigil::test::read_text(dir_ / out);
  }
  static inline fs::path dir_;
  static inline std::size_t guards_ = 0;
};

TEST_F(Draw, PngHasSignatureAndRequestedWidth) {
  const auto png = draw("map.png", "--width 640");
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(png, 16), 640u);
  const auto height = big_endian(png, 20);
  EXPECT_GT(height, 100u);  // office is roughly square; the caption adds a band
  EXPECT_LT(height, 1280u);
}

TEST_F(Draw, SvgHasOneMarkerPerGuardAndIsDeterministic) {
  const auto a = draw("a.svg");
  EXPECT_NE(a.find("<svg"), std::string::npos);
  EXPECT_EQ(count(a, guard_fill()), guards_);
  const auto b = draw("b.svg");
  EXPECT_EQ(a, b);
}

TEST_F(Draw, VisibilityAndCoverageLayers) {
  const auto plain = draw("plain.svg");
  const auto vis = draw("vis.svg", "--visibility");
  EXPECT_EQ(count(vis, guard_fill()), guards_);
  EXPECT_GT(vis.size(), plain.size());  // one region per guard on top
  const auto r = run_vigil("draw generated:office:1 --solution " + (dir_ / "sol.json").string() + " --coverage -o " +
                           (dir_ / "cov.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 uncovered pieces"), std::string::npos) << r.output;  // a verified plan
}

TEST_F(Draw, PdfAndMapOnly) {
  EXPECT_EQ(draw("map.pdf").substr(0, 5), "%PDF-");
  const auto r = run_vigil("draw generated:office:1 -o " + (dir_ / "bare.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count(vigil::test::read_text(dir_ / "bare.svg"), guard_fill()), 0u);
}

TEST_F(Draw, Errors) {
  const std::string sol = (dir_ / "sol.json").string();
  auto r = run_vigil("draw generated:office:1 --solution " + sol + " -o " + (dir_ / "x.gif").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(".svg, .png or .pdf"), std::string::npos) << r.output;
  r = run_vigil("draw generated:office:1 --visibility -o " + (dir_ / "x.svg").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::ofstream(dir_ / "bad.json") << "{\n  \"guards\": [[1, 2],\n  oops\n}\n";
  r = run_vigil("draw generated:office:1 --solution " + (dir_ / "bad.json").string() + " -o " + (dir_ / "x.svg").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("bad.json:3:"), std::string::npos) << r.output;
  std::ofstream(dir_ / "outside.json") << R"({"range": 5, "guards": [[-1000, -1000]]})";
  r = run_vigil("draw generated:office:1 --solution " + (dir_ / "outside.json").string() + " -o " + (dir_ / "x.svg").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("guards[0] lies outside"), std::string::npos) << r.output;
  r = run_vigil("draw generated:office:1 --solution " + sol + " -o " + (dir_ / "no_such_dir" / "x.png").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot write"), std::string::npos) << r.output;
}

}  // namespace
