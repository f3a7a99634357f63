// The solution document's one reader and writer (experiments/pipeline/solution.hpp): what
// place_guards writes reads back to the same bytes, a bare guard file is a solution, and every
// malformed typed field is an InputError naming the key, checked against hand-written documents.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "experiments/pipeline/pipeline.hpp"
#include "experiments/pipeline/solution.hpp"

namespace vigil::experiments {
namespace {

nlohmann::json hand_written() {
  return nlohmann::json::parse(R"({
    "map": "generated:office:1",
    "workspace": {"relevance": 0.05, "filter": "inside", "robot_radius": 0.2, "area": 97.5, "repair": true},
    "range": "inf", "disk_vertices": 16, "algorithm": "bp", "params": {"area_tolerance": 1e-5, "reduce": true},
    "seed": 7, "guards": [[1, 2], [3.5, 4]],
    "coverage": {"covered_fraction": 1}, "tour": {"length": 5, "path": [[1, 2], [3.5, 4], [1, 2]]},
    "version": "x", "future_key": [1, 2, 3]})");
}

TEST(Solution, HandWrittenDocumentReadsIntoItsFields) {
  const auto s = solution_from_json(hand_written(), "s.json");
  EXPECT_EQ(s.map, "generated:office:1");
  ASSERT_TRUE(s.workspace.has_value());
  EXPECT_EQ(s.workspace->free_space.relevance, 0.05);
  EXPECT_TRUE(s.workspace->free_space.inside_filter);
  EXPECT_EQ(s.workspace->free_space.robot_radius, 0.2);
  EXPECT_EQ(s.workspace->area, 97.5);
  EXPECT_TRUE(s.workspace->repair);
  EXPECT_TRUE(repaired(s));
  ASSERT_TRUE(s.range.has_value());
  EXPECT_TRUE(s.range->unlimited());
  EXPECT_EQ(s.range->disk_vertices, 16);
  EXPECT_EQ(s.algorithm, "bp");
  EXPECT_EQ(s.area_tolerance(), 1e-5);
  EXPECT_EQ(s.seed, 7u);
  ASSERT_EQ(s.guards.size(), 2u);
  EXPECT_EQ(s.guards[1].x, 3.5);
  ASSERT_TRUE(s.tour_path.has_value());
  EXPECT_EQ(s.tour_path->size(), 3u);
  EXPECT_EQ((*s.tour_path)[1].x, 3.5);
  EXPECT_FALSE(s.rest["tour"].contains("path"));  // one copy: the typed one
  EXPECT_EQ(s.rest["future_key"], nlohmann::json::parse("[1, 2, 3]"));  // unknown keys pass through
  EXPECT_EQ(to_json(s), hand_written());
}

TEST(Solution, ABareGuardFileIsASolutionAndStaysBare) {
  const auto doc = nlohmann::json::parse(R"({"guards": [[0, 0]]})");
  const auto s = solution_from_json(doc, "g.json");
  EXPECT_FALSE(s.range.has_value());
  EXPECT_FALSE(s.workspace.has_value());
  EXPECT_FALSE(repaired(s));
  EXPECT_EQ(s.area_tolerance(), 1e-6);
  EXPECT_FALSE(s.tour_path.has_value());
  EXPECT_EQ(to_json(s), doc);
}

TEST(Solution, WhatPlaceGuardsWritesReadsBackToTheSameDocument) {
  const auto env = load_environment("generated:office:1", "", {.relevance = 0.05, .robot_radius = 0.0});
  PlacementSpec spec;
  spec.algorithm = "rds";
  spec.range.range = 5;
  spec.seed = 3;
  spec.repair = true;
  auto doc = place_guards(env, spec);
  add_tour(doc, env, {});
  EXPECT_EQ(to_json(solution_from_json(doc, "place")).dump(), doc.dump());
}

TEST(Solution, EveryMalformedFieldNamesItsKey) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"map": 3})", "\"map\" must be a string"},
      {R"({"workspace": 1})", "\"workspace\" must be an object"},
      {R"({"workspace": {"relevance": -1}})", "\"workspace.relevance\" must be a number >= 0"},
      {R"({"workspace": {"robot_radius": "a"}})", "\"workspace.robot_radius\" must be a number >= 0"},
      {R"({"workspace": {"filter": "outside"}})", "\"workspace.filter\" must be \"paper\" or \"inside\""},
      {R"({"workspace": {"repair": 1}})", "\"workspace.repair\" must be true or false"},
      {R"({"range": 0})", "\"range\" must be a positive number or \"inf\""},
      {R"({"range": "infinite"})", "\"range\" must be a positive number or \"inf\""},
      {R"({"range": 4, "disk_vertices": 2})", "\"disk_vertices\" must be an integer between 3 and 100000"},
      {R"({"disk_vertices": 24})", "\"disk_vertices\" without \"range\""},
      {R"({"params": []})", "\"params\" must be an object"},
      {R"({"params": {"area_tolerance": "big"}})", "\"params.area_tolerance\" must be a number"},
      {R"({"seed": -1})", "\"seed\" must be an integer >= 0"},
      {R"({"tour": {"path": [[0]]}})", "tour.path[0] must be a pair of numbers"},
  };
  for (const auto& [extra, message] : cases) {
    auto doc = nlohmann::json::parse(extra);
    doc["guards"] = nlohmann::json::parse("[[0, 0]]");
    try {
      (void)solution_from_json(doc, "bad.json");
      ADD_FAILURE() << extra << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << extra << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)solution_from_json(nlohmann::json::parse(R"({"range": 4})"), "x"), InputError);  // no guards
}

}  // namespace
}  // namespace vigil::experiments
