// The job record's one writer and one reader (experiments/record/job_record.hpp): a hand-built
// record serialises to a hand-written document, a hand-written document reads into the expected
// fields, what a real sweep job writes reads back to the same document, and every malformed typed
// field is an InputError naming the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"
#include "experiments/record/job_record.hpp"
#include "experiments/sweep/config.hpp"
#include "experiments/sweep/jobs.hpp"
#include "experiments/sweep/record.hpp"

namespace vigil::experiments {
namespace {

using nlohmann::json;

TEST(JobRecord, HandBuiltRecordWritesTheHandWrittenDocument) {
  JobRecord r;
  r.source = "never written";
  r.job = "m/d=inf/BP/seed=2", r.map = "m.txt", r.map_label = "m", r.algorithm = "BP", r.planner = "bp";
  r.range = std::numeric_limits<double>::infinity();
  r.disk_vertices = 24;
  r.params = {{"boundary", 0.5}};
  r.seed = 2;
  r.ok = true;
  r.guards = 3;
  r.coverage = {{"covered_fraction", 1}};
  r.tour = RecordTour{12.5, 12.0, "shortest_path_one_tree", "dense", false, 1, 10, 20};
  r.stats = {{"guards", 3}};
  PositionDisturbance p;
  p.sigma_a = 0.14, p.sigma_r = 0.08, p.repetitions = 2, p.coverage_pct = {99.5, 100};
  p.coverage_pct_mean = 99.75, p.coverage_pct_sd = 0.25, p.coverage_pct_min = 99.5, p.outside_w = 1, p.moved_into_w = 1;
  r.position.push_back(p);
  r.range_reduction.push_back({0.9, 9, 99.9});
  r.map_properties = {{"holes", 1}};
  r.solution_file = "solutions/x.json";
  r.timing = {{"total", 0.5}};
  const json expected = json::parse(R"({
    "job": "m/d=inf/BP/seed=2", "map": "m.txt", "map_label": "m", "range": "inf", "disk_vertices": 24,
    "algorithm": "BP", "planner": "bp", "params": {"boundary": 0.5}, "seed": 2, "status": "ok",
    "guards": 3, "coverage": {"covered_fraction": 1}, "stats": {"guards": 3},
    "tour": {"length": 12.5, "lower_bound": 12.0, "lower_bound_kind": "shortest_path_one_tree",
             "distances": "dense", "exact": false, "tsp_seed": 1, "roadmap_nodes": 10, "roadmap_edges": 20},
    "disturbance": {"position": [{"sigma_a": 0.14, "sigma_r": 0.08, "mode": "per_guard", "outside": "nearest",
                                  "repetitions": 2, "coverage_pct": [99.5, 100], "coverage_pct_mean": 99.75,
                                  "coverage_pct_sd": 0.25, "coverage_pct_min": 99.5, "outside_w": 1,
                                  "moved_into_w": 1, "dropped": 0}],
                    "range": [{"fraction": 0.9, "range": 9, "coverage_pct": 99.9}]},
    "map_properties": {"holes": 1}, "solution_file": "solutions/x.json", "timing_s": {"total": 0.5}})");
  EXPECT_EQ(to_json(r), expected) << to_json(r).dump(1);

  JobRecord f;
  f.job = "m/d=4/X/seed=1", f.map = "m.txt", f.map_label = "m", f.algorithm = "X", f.planner = "external";
  f.range = 4, f.disk_vertices = 24, f.seed = 1;
  f.command = std::vector<std::string>{"python3", "x.py"};
  f.error = "exited with status 3", f.error_kind = "external_exit", f.error_stage = "plan";
  f.log = "oops\n";
  EXPECT_EQ(to_json(f), json::parse(R"({
    "job": "m/d=4/X/seed=1", "map": "m.txt", "map_label": "m", "range": 4, "disk_vertices": 24,
    "algorithm": "X", "planner": "external", "params": {}, "seed": 1, "status": "failed",
    "command": ["python3", "x.py"], "error": "exited with status 3", "error_kind": "external_exit",
    "error_stage": "plan", "log": "oops\n", "solution_file": null})"));
}

TEST(JobRecord, HandWrittenDocumentReadsIntoItsFields) {
  const auto r = job_record_from_json(json::parse(R"({
    "job": "j", "map": "m.txt", "map_label": "m", "range": 2.5, "disk_vertices": 16, "algorithm": "RDS",
    "planner": "rds", "params": {"samples": 25}, "seed": 4, "status": "ok", "guards": 9,
    "coverage": {"covered_fraction": 1, "range": 2.25}, "raw_map": {"repaired": false},
    "tour": {"length": 30, "lower_bound": null, "exact": true},
    "disturbance": {"position": [{"sigma_a": 0.1, "sigma_r": 0.2, "coverage_pct_mean": 99}], "range": []},
    "solution_file": null})"), "runs.jsonl", 7);
  EXPECT_EQ(r.source, "runs.jsonl:7");
  EXPECT_EQ(r.range, 2.5);
  EXPECT_EQ(r.disk_vertices, 16);
  EXPECT_EQ(r.seed, 4u);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.guards, 9);
  ASSERT_TRUE(r.planned_range().has_value());
  EXPECT_EQ(*r.planned_range(), 2.25);
  ASSERT_TRUE(r.tour_length().has_value());
  EXPECT_EQ(*r.tour_length(), 30);
  EXPECT_FALSE(r.tour->lower_bound.has_value());
  EXPECT_TRUE(r.tour->exact);
  EXPECT_EQ(r.raw_map, json::parse(R"({"repaired": false})"));
  ASSERT_EQ(r.position.size(), 1u);
  EXPECT_EQ(r.position[0].mode, "per_guard");
  EXPECT_EQ(r.position[0].coverage_pct_mean, 99);
  EXPECT_FALSE(r.position[0].coverage_pct_min.has_value());
  EXPECT_TRUE(r.solution_file.empty());
  EXPECT_FALSE(r.command.has_value());
}

std::string error_of(const json& j) {
  try {
    job_record_from_json(j, "runs.jsonl", 3);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JobRecord, MalformedFieldsNameTheirKey) {
  const json good = json::parse(R"({"job": "j", "map": "m", "map_label": "m", "range": 4, "disk_vertices": 24,
      "algorithm": "A", "planner": "cpp", "params": {}, "seed": 1, "status": "ok", "guards": 1})");
  ASSERT_EQ(error_of(good), "");
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"range", 0}}, "field \"range\": must be positive"},
      {{{"status", "done"}}, "field \"status\": expected \"ok\" or \"failed\""},
      {{{"guards", -1}}, "field \"guards\": must be at least 0"},
      {{{"tour", {{"length", -2}}}}, "field \"tour.length\": must not be negative"},
      {{{"tour", {{"length", 2}, {"exact", "yes"}}}}, "field \"tour.exact\""},
      {{{"tour", {{"length", 2}, {"tsp_seed", -1}}}}, "field \"tour.tsp_seed\""},
      {{{"coverage", {{"range", -1}}}}, "field \"coverage.range\""},
      {{{"coverage", 3}}, "field \"coverage\": expected an object or null"},
      {{{"command", json::array()}}, "field \"command\": expected a non-empty array of strings"},
      {{{"disturbance", {{"position", {{{"sigma_a", 1}, {"sigma_r", 1}, {"coverage_pct_mean", 1}, {"coverage_pct", {1, "x"}}}}}}}},
       "field \"disturbance.position[0].coverage_pct[1]\""},
      {{{"solution_file", "../x.json"}}, "field \"solution_file\": expected a path inside the sweep folder"},
  };
  for (const auto& [patch, message] : cases) {
    json j = good;
    j.merge_patch(patch);
    const auto error = error_of(j);
    EXPECT_NE(error.find("runs.jsonl:3"), std::string::npos) << patch.dump() << " -> " << error;
    EXPECT_NE(error.find(message), std::string::npos) << patch.dump() << " -> " << error;
  }
}

// What the sweep writes for a real job (placement, tour, disturbance) reads back into the same
// values, checked against the document with plain JSON access, and writes the same document again.
TEST(JobRecord, RealSweepRecordReadsBackToTheSameDocument) {
  const auto config = sweep::parse_config(json::parse(R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": 1,
      "algorithms": [{"label": "BP", "planner": "bp"}],
      "disturbance": {"position": {"sigmas": [{"sigma_a": 14, "sigma_r": 8}], "unit": "cm", "repetitions": 2},
                      "range_reduction": {"5": [0.9]}}})"),
                                          "cfg.json", {});
  sweep::EnvironmentCache cache(config, {});
  const auto jobs = sweep::enumerate_jobs(config);
  ASSERT_EQ(jobs.size(), 1u);
  const json written = to_json(sweep::run_job(config, jobs[0], cache, ::testing::TempDir()));
  ASSERT_EQ(written["status"], "ok") << written.dump();
  const auto r = job_record_from_json(written, "runs.jsonl", 1);
  EXPECT_EQ(r.guards, written["guards"].get<int>());
  EXPECT_EQ(*r.tour_length(), written["tour"]["length"].get<double>());
  EXPECT_EQ(*r.tour->lower_bound, written["tour"]["lower_bound"].get<double>());
  ASSERT_EQ(r.position.size(), 1u);
  EXPECT_EQ(r.position[0].coverage_pct.size(), 2u);
  EXPECT_EQ(r.position[0].coverage_pct_mean, written["disturbance"]["position"][0]["coverage_pct_mean"].get<double>());
  ASSERT_EQ(r.range_reduction.size(), 1u);
  EXPECT_EQ(r.range_reduction[0].range, 4.5);
  EXPECT_EQ(to_json(r), written);
  EXPECT_EQ(to_json(r).dump(), written.dump());  // the same bytes, not only equal values
}

}  // namespace
}  // namespace vigil::experiments
