// Map generators: deterministic per seed, valid, paper-sized, and exact through format/parse.

#include <gtest/gtest.h>

#include "common/input_error.hpp"
#include "geometry/map/generate.hpp"

namespace vigil::geometry {
namespace {

TEST(MapGenerate, Kinds) {
  EXPECT_EQ(generator_kinds(), (std::vector<std::string>{"hall", "maze", "office"}));
}

TEST(MapGenerate, UnknownKindListsKinds) {
  try {
    generate_map("castle", 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("unknown map kind 'castle' (kinds: hall, maze, office)"), std::string::npos) << e.what();
  }
}

TEST(MapGenerate, ValidAndPaperSized) {
  for (const std::string& kind : generator_kinds()) {
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
      SCOPED_TRACE(kind + " " + std::to_string(seed));
      const Map m = generate_map(kind, seed);
      EXPECT_NO_THROW(validate_map(m, m.name));
      EXPECT_EQ(m.name, kind + "-" + std::to_string(seed));
      const MapInfo info = map_info(m);
      EXPECT_GE(info.width, 15.0);
      EXPECT_LE(info.width, 45.0);
      EXPECT_GE(info.height, 15.0);
      EXPECT_LE(info.height, 45.0);
      if (kind != "maze") {
        EXPECT_GE(info.holes, 1);
      }
      EXPECT_GT(info.free_area, 0.3 * info.width * info.height);
    }
  }
}

TEST(MapGenerate, Deterministic) {
  for (const std::string& kind : generator_kinds()) {
    SCOPED_TRACE(kind);
    EXPECT_EQ(format_map(generate_map(kind, 42)), format_map(generate_map(kind, 42)));
    EXPECT_NE(format_map(generate_map(kind, 1)), format_map(generate_map(kind, 2)));
  }
}

TEST(MapGenerate, RoundTripIsExact) {
  for (const std::string& kind : generator_kinds()) {
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
      SCOPED_TRACE(kind + " " + std::to_string(seed));
      const Map m = generate_map(kind, seed);
      LoadReport report;
      const Map back = parse_map(format_map(m), "rt", &report);
      EXPECT_EQ(back.border, m.border);
      EXPECT_EQ(back.holes, m.holes);
      EXPECT_TRUE(report.warnings.empty());  // generators emit no redundant vertices
    }
  }
}

}  // namespace
}  // namespace vigil::geometry
