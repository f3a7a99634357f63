// experiments/report: the page's building blocks against independent oracles (RFC 4648's test
// vectors for base64, the five HTML special characters), and the page from hand-made tables.
#include <gtest/gtest.h>

#include "experiments/report/report.hpp"

namespace {

using namespace vigil::experiments;

TEST(Report, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(report::base64(""), "");
  EXPECT_EQ(report::base64("f"), "Zg==");
  EXPECT_EQ(report::base64("fo"), "Zm8=");
  EXPECT_EQ(report::base64("foo"), "Zm9v");
  EXPECT_EQ(report::base64("foob"), "Zm9vYg==");
  EXPECT_EQ(report::base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(report::base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(report::base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(Report, HtmlEscapeCoversTextAndAttributes) {
  EXPECT_EQ(report::html_escape("a<b>&\"c'd"), "a&lt;b&gt;&amp;&quot;c&#39;d");
  EXPECT_EQ(report::html_escape("σ_GR ≤ 0.05"), "σ_GR ≤ 0.05");  // UTF-8 passes through
}

TEST(Report, TablesAndFiguresFromHandMadeInput) {
  tables::Table t{"comparison_x", "Table X: <made up>", {"map", "algorithm", "d [m]", "GR (paper)", "GR (ours)"},
                  {{"alpha", "RDS", "inf", "0.40", "0.60"}, {"beta", "BP", "5", "0.50", "0.52"}}, {"a note"}, {}};
  t.paper_deltas.push_back({0, 3, 4, 0.40, 0.60, 0.1, "stated"});
  t.paper_deltas.push_back({1, 3, 4, 0.50, 0.52, 0.1, "stated"});
  tables::TableSet set;
  set.comparison.push_back(t);
  std::vector<vigil::experiments::JobRecord> records(1);
  records[0].map_label = "alpha", records[0].algorithm = "RDS", records[0].ok = true;
  report::ReportInput in;
  in.dir = "DIR";
  in.records = &records;
  in.tables = &set;
  in.charts.push_back({"fig8-gr", "Fig. 8", "<svg/>", "", "", ""});
  const auto page = report::render_report(in);
  EXPECT_NE(page.find("<caption>Table X: &lt;made up&gt;</caption>"), std::string::npos);
  EXPECT_NE(page.find("<tr data-filter data-map=\"alpha\" data-algorithm=\"RDS\" data-range=\"inf\">"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"num off\" title=\"|ours - paper| = 0.2 &gt; 0.1 (stated)\">0.60</td>"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"num within\" title=\"|ours - paper| = 0.02 &lt;= 0.1 (stated)\">0.52</td>"), std::string::npos);
  EXPECT_NE(page.find("1 of 2 values of ours beside the paper&#39;s differ"), std::string::npos);
  EXPECT_NE(page.find("src=\"data:image/svg+xml;base64,PHN2Zy8+\""), std::string::npos);  // base64("<svg/>")
  EXPECT_NE(page.find("no manifest.json in the sweep folder"), std::string::npos);
  EXPECT_EQ(page, report::render_report(in));
}

}  // namespace
