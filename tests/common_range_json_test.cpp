// The one spelling of a visibility range (common/range_json.hpp): "inf" or a positive number, in
// JSON and in text; everything else is refused, and the text form reads back bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/range_json.hpp"

namespace vigil {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(RangeJson, InfAndPositiveNumbersAreRanges) {
  EXPECT_EQ(range_to_json(kInf), nlohmann::json("inf"));
  EXPECT_EQ(range_to_json(4.0), nlohmann::json(4.0));
  EXPECT_EQ(range_from_json(nlohmann::json("inf")), kInf);
  EXPECT_EQ(range_from_json(nlohmann::json(1.5)), 1.5);
  EXPECT_EQ(range_from_json(nlohmann::json(10)), 10.0);  // an integer is a number of metres too
}

TEST(RangeJson, EverythingElseIsRefused) {
  for (const auto& bad : {nlohmann::json(0), nlohmann::json(-2.0), nlohmann::json("Inf"), nlohmann::json("infinity"),
                          nlohmann::json("4"), nlohmann::json(nullptr), nlohmann::json(true), nlohmann::json::array()})
    EXPECT_FALSE(range_from_json(bad).has_value()) << bad.dump();
}

TEST(RangeText, ShortestFormsAndRefusals) {
  EXPECT_EQ(range_to_text(kInf), "inf");
  EXPECT_EQ(range_to_text(4.0), "4");
  EXPECT_EQ(range_to_text(1.5), "1.5");
  EXPECT_EQ(range_to_text(0.1), "0.1");
  EXPECT_EQ(range_from_text("inf"), kInf);
  EXPECT_EQ(range_from_text("2"), 2.0);
  EXPECT_EQ(range_from_text("1e1"), 10.0);
  for (const char* bad : {"", "0", "-1", "nan", "infinity", "4m", " 4", "4 ", "1e400", "--4"})
    EXPECT_FALSE(range_from_text(bad).has_value()) << '"' << bad << '"';
}

TEST(RangeText, ReadsBackBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-6, 6);
  for (int i = 0; i < 2000; ++i) {
    const double d = std::pow(10.0, exponent(rng));
    const auto back = range_from_text(range_to_text(d));
    ASSERT_TRUE(back.has_value()) << range_to_text(d);
    EXPECT_EQ(*back, d) << range_to_text(d);
  }
}

}  // namespace
}  // namespace vigil
