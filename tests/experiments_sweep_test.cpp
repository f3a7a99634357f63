// Sweep configs, job enumeration, shards and runs.jsonl handling (experiments/sweep): every bad
// config is rejected with its JSON path before anything runs; job ids and shards are
// deterministic; the BP boundary tables of the paper land in the right jobs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "common/input_error.hpp"
#include "experiments/sweep/config.hpp"
#include "experiments/sweep/jobs.hpp"
#include "experiments/sweep/record.hpp"
#include "experiments/sweep/runs_file.hpp"

namespace vigil::sweep {
namespace {

using json = nlohmann::json;

json base() {
  return json::parse(R"({
    "maps": ["generated:office:1"],
    "ranges": ["inf", 5, 1.5],
    "algorithms": [{"label": "CPP", "planner": "cpp", "seeds": [1]},
                   {"label": "RDS", "planner": "rds", "params": {"samples": 5}},
                   {"label": "BP", "planner": "bp"}],
    "seeds": 2})");
}

SweepConfig parse(const json& j) { return parse_config(j, "cfg.json", {}); }

std::string error_of(const json& j) {
  try {
    parse(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct BadCase {
  const char* patch;     // JSON merge patch applied to base()
  const char* message;   // expected in the error, after "cfg.json: "
};

TEST(SweepConfig, EveryBadConfigNamesItsJsonPath) {
  const BadCase cases[] = {
      {R"({"mapz": 1})", "$: unknown key \"mapz\""},
      {R"({"maps": null})", "$: missing required key \"maps\""},
      {R"({"maps": []})", "$.maps: expected a non-empty list"},
      {R"({"maps": "generated:office:1"})", "$.maps: expected a list, got string"},
      {R"({"maps": ["nope/missing.txt"]})", "$.maps[0]: nope/missing.txt"},
      {R"({"maps": ["generated:castle:1"]})", "$.maps[0]: map generator: unknown map kind 'castle'"},
      {R"({"maps": [{"map": "generated:office:1", "labl": "x"}]})", "$.maps[0]: unknown key \"labl\""},
      {R"({"maps": [{"map": "generated:office:1", "label": "a/b"}]})", "$.maps[0].label: label \"a/b\" may only"},
      {R"({"maps": ["generated:office:1", "generated:office:1"]})", "$.maps[1]: duplicate map label \"office-1\""},
      {R"({"maps": [{"map": "generated:office:1", "bp_boundary": [{"range": 2, "up_to": 3, "b": 1}]}]})",
       "$.maps[0].bp_boundary[0]: expected exactly one of \"range\" and \"up_to\""},
      {R"({"maps": [{"map": "generated:office:1", "bp_boundary": [{"up_to": 3, "b": -1}]}]})",
       "$.maps[0].bp_boundary[0].b: expected a boundary distance b in metres > 0"},
      {R"({"ranges": []})", "$.ranges: expected a non-empty list"},
      {R"({"maps": [{"map": "generated:office:1", "ranges": [2]}]})", "$.maps[0].ranges[0]: range 2 is not one of $.ranges"},
      {R"({"maps": [{"map": "generated:office:1", "ranges": []}]})", "$.maps[0].ranges: expected a non-empty list"},
      {R"({"maps": [{"map": "generated:office:1", "ranges": [5, 5]}]})", "$.maps[0].ranges[1]: duplicate range 5"},
      {R"({"ranges": [5, -2]})", "$.ranges[1]: expected a range in metres > 0, got -2"},
      {R"({"ranges": [0]})", "$.ranges[0]: expected a range in metres > 0, got 0"},
      {R"({"ranges": ["infinite"]})", "$.ranges[0]: expected a positive number of metres or \"inf\""},
      {R"({"ranges": [5, 5.0]})", "$.ranges[1]: duplicate range 5"},
      {R"({"disk_vertices": 2})", "$.disk_vertices: expected integer >= 3 and <= 100000, got 2"},
      {R"({"disk_vertices": 24.5})", "$.disk_vertices: expected integer >= 3"},
      {R"({"workspace": {"relevance": -1}})", "$.workspace.relevance: expected a relevance r in metres >= 0"},
      {R"({"algorithms": []})", "$.algorithms: expected a non-empty list"},
      {R"({"algorithms": [{"label": "X", "planner": "genetic"}]})", "$.algorithms[0].planner: unknown planner \"genetic\""},
      {R"({"algorithms": [{"planner": "cpp"}]})", "$.algorithms[0]: missing required key \"label\""},
      {R"({"algorithms": [{"label": "A", "planner": "cpp"}, {"label": "A", "planner": "rds"}]})",
       "$.algorithms[1].label: duplicate algorithm label \"A\""},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"sample": 5}}]})",
       "$.algorithms[0].params.sample: planner \"rds\" has no parameter \"sample\""},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"samples": 0}}]})",
       "$.algorithms[0].params.samples: expected integer in [1, 10000], got 0"},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"samples": "5"}}]})",
       "$.algorithms[0].params.samples: expected an integer, got string"},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"samples": 2.5}}]})",
       "$.algorithms[0].params.samples: expected an integer, got 2.5"},
      // Values are checked against the planner's declarations (planners/params.hpp), so a misspelt
      // enum fails here, not in every job (issue 10 §2).
      {R"({"algorithms": [{"label": "C", "planner": "cpp", "params": {"partition": "triangels"}}]})",
       "$.algorithms[0].params.partition: expected one of \"hertel_mehlhorn\", \"triangles\", \"trapezoids\", "
       "\"trapezoids_merged\", got \"triangels\""},
      {R"({"algorithms": [{"label": "B", "planner": "bp", "params": {"large_region_circle": "arcs"}}]})",
       "$.algorithms[0].params.large_region_circle: expected one of \"vertices\", \"arc\", got \"arcs\""},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"border_sampling": "area"}}]})",
       "$.algorithms[0].params.border_sampling: expected one of \"arc_length\", \"component_area\""},
      {R"({"algorithms": [{"label": "R", "planner": "rds", "params": {"reduce_uncovered": "other"}}]})",
       "$.algorithms[0].params.reduce_uncovered: expected one of \"unpaired\", \"others\", got \"other\""},
      {R"({"algorithms": [{"label": "G", "planner": "greedy", "params": {"candidates": -1}}]})",
       "$.algorithms[0].params.candidates: expected integer in [0, 10000], got -1"},
      {R"({"algorithms": [{"label": "C", "planner": "cpp", "params": {"reduce": 1}}]})",
       "$.algorithms[0].params.reduce: expected true or false, got number"},
      {R"({"algorithms": [{"label": "B", "planner": "bp", "params": {"boundary": -0.5}}]})",
       "$.algorithms[0].params.boundary: expected number >= 0, got -0.5"},
      {R"({"algorithms": [{"label": "B", "planner": "bp", "params": []}]})",
       "$.algorithms[0].params: expected an object of planner parameters"},
      {R"({"algorithms": [{"label": "C", "planner": "cpp", "seeds": []}]})", "$.algorithms[0].seeds: expected a non-empty list"},
      {R"({"seeds": 0})", "$.seeds: expected integer >= 1 and <= 1000000, got 0"},
      {R"({"seeds": []})", "$.seeds: expected a non-empty list"},
      {R"({"seeds": [1, -3]})", "$.seeds[1]: expected an integer >= 0, got -3"},
      {R"({"seeds": [4, 4]})", "$.seeds[1]: duplicate seed 4"},
      {R"({"seeds": "all"})", "$.seeds: expected a count (integer >= 1) or a list of seeds, got string"},
      {R"({"tsp": {"kicks": -5}})", "$.tsp.kicks: expected integer >= -1, got -5"},
      {R"({"tsp": {"budget": 5}})", "$.tsp: unknown key \"budget\""},
      {R"({"tsp": {"time_limit": -1}})", "$.tsp.time_limit: expected a number of seconds >= 0"},
      {R"({"disturbance": {"positions": {}}})", "$.disturbance: unknown key \"positions\""},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 14, "sigma_r": 8}]}}})",
       "$.disturbance.position: missing required key \"unit\""},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 14, "sigma_r": 8}], "unit": "mm"}}})",
       "$.disturbance.position.unit: expected \"m\" or \"cm\""},
      {R"({"disturbance": {"position": {"sigmas": [], "unit": "cm"}}})", "$.disturbance.position.sigmas: expected a non-empty list"},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": -1, "sigma_r": 8}], "unit": "cm"}}})",
       "$.disturbance.position.sigmas[0].sigma_a: expected a standard deviation >= 0"},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 1}], "unit": "cm"}}})",
       "$.disturbance.position.sigmas[0]: missing required key \"sigma_r\""},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 1, "sigma_r": 1}], "unit": "cm", "mode": "global"}}})",
       "$.disturbance.position.mode: expected \"per_guard\" or \"per_solution_bias\""},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 1, "sigma_r": 1}], "unit": "cm", "outside": "drop"}}})",
       "$.disturbance.position.outside: expected \"nearest\", \"sees_nothing\" or \"resample\""},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 1, "sigma_r": 1}], "unit": "cm", "repetitions": 0}}})",
       "$.disturbance.position.repetitions: expected integer >= 1"},
      {R"({"disturbance": {"position": {"sigmas": [{"sigma_a": 1, "sigma_r": 1}], "unit": "cm", "ranges": [7]}}})",
       "$.disturbance.position.ranges[0]: range 7 is not one of $.ranges"},
      {R"({"disturbance": {"range_reduction": {"7": [0.9]}}})", "$.disturbance.range_reduction.7: range 7 is not one of $.ranges"},
      {R"({"disturbance": {"range_reduction": {"inf": [0.9]}}})",
       "$.disturbance.range_reduction.inf: expected a finite range in metres as the key"},
      {R"({"disturbance": {"range_reduction": {"5": [0.9, 1.5]}}})",
       "$.disturbance.range_reduction.5[1]: expected a fraction of d in (0, 1], got 1.5"},
      {R"({"disturbance": {"range_reduction": {"5": []}}})", "$.disturbance.range_reduction.5: expected a non-empty list"},
      {R"({"outputs": {"keep_solutions": "yes"}})", "$.outputs.keep_solutions: expected true or false, got string"},
      {R"({"description": 5})", "$.description: expected a string, got number"},
  };
  for (const auto& c : cases) {
    json config = base();
    config.merge_patch(json::parse(c.patch));
    const std::string message = error_of(config);
    EXPECT_NE(message.find(std::string("cfg.json: ") + c.message), std::string::npos)
        << "patch " << c.patch << "\n  got: " << message << "\n  expected: " << c.message;
  }
  EXPECT_NE(error_of(json::array()).find("cfg.json: $: expected an object, got array"), std::string::npos);
}

// workspace.repair and workspace.filter (issue 10 §1): validated with their paths, written into
// the resolved config only when they differ from the paper's procedure (so older folders resume),
// and the record of a repaired job carries the raw-map check of the repaired plan.
TEST(SweepConfig, RepairAndFilterVariant) {
  EXPECT_NE(error_of(json::parse(R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": 1,
      "algorithms": [{"label": "BP", "planner": "bp"}], "workspace": {"filter": "outside"}})"))
                .find("$.workspace.filter: expected \"paper\" or \"inside\""),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": 1,
      "algorithms": [{"label": "BP", "planner": "bp"}], "workspace": {"repair": 1}})"))
                .find("$.workspace.repair"),
            std::string::npos);
  const auto paper = parse(base());
  EXPECT_FALSE(paper.repair);
  EXPECT_FALSE(paper.resolved["workspace"].contains("repair"));
  EXPECT_FALSE(paper.resolved["workspace"].contains("filter"));
  auto j = json::parse(R"({"maps": ["generated:office:1"], "ranges": [5], "seeds": 1,
      "algorithms": [{"label": "BP", "planner": "bp"}], "workspace": {"repair": true, "filter": "inside"}})");
  const auto config = parse(j);
  EXPECT_TRUE(config.repair);
  EXPECT_TRUE(config.workspace.inside_filter);
  EXPECT_EQ(config.resolved["workspace"]["repair"], true);
  EXPECT_EQ(config.resolved["workspace"]["filter"], "inside");
  EXPECT_TRUE(parse(config.resolved).repair);  // the resolved config loads to itself

  EnvironmentCache cache(config, {});
  const auto jobs = enumerate_jobs(config);
  ASSERT_EQ(jobs.size(), 1u);
  const auto record = to_json(run_job(config, jobs[0], cache, ::testing::TempDir()));
  ASSERT_EQ(record["status"], "ok") << record.dump();
  EXPECT_EQ(record["coverage"]["workspace"], "raw");
  EXPECT_EQ(record["raw_map"]["repaired"], true);
  EXPECT_EQ(record["raw_map"]["coverage"]["complete"], true);
  EXPECT_EQ(record["raw_map"]["tour"]["valid"], true);
  EXPECT_EQ(record["raw_map"]["guards_planned"].get<std::size_t>() + record["raw_map"]["guards_repair"].get<std::size_t>(),
            record["guards"].get<std::size_t>());
}

TEST(SweepConfig, LoadConfigReportsTheFileForUnreadableOrInvalidJson) {
  const auto dir = std::filesystem::temp_directory_path() / ("vigil_sweep_cfg_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "broken.json") << "{\"maps\": [";
  try {
    load_config(dir / "broken.json", {});
    FAIL() << "accepted invalid JSON";
  } catch (const InputError& e) {
    // The line of the syntax error (the end of the one-line file) is part of the message.
    EXPECT_NE(std::string(e.what()).find((dir / "broken.json").string() + ":1: invalid JSON"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_config(dir / "absent.json", {}), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SweepConfig, ResolvedConfigHasEveryDefaultAndParsesToItself) {
  json config = base();
  config["disturbance"] = json::parse(R"({"position": {"sigmas": [{"sigma_a": 14, "sigma_r": 8}], "unit": "cm"},
                                          "range_reduction": {"5": [0.98, 0.9]}})");
  const auto c = parse(config);
  EXPECT_EQ(c.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(c.algorithms[0].seeds, (std::vector<std::uint64_t>{1}));
  EXPECT_EQ(c.algorithms[1].seeds, c.seeds);
  EXPECT_EQ(c.disk_vertices, 24);
  EXPECT_DOUBLE_EQ(c.workspace.relevance, 0.05);  // the paper's r = 5 cm
  ASSERT_EQ(c.disturbance.position.size(), 1u);
  EXPECT_EQ(c.disturbance.position[0].sigma_a, 0.14);  // cm -> m exactly
  EXPECT_EQ(c.disturbance.position[0].sigma_r, 0.08);
  EXPECT_EQ(c.disturbance.position[0].repetitions, 20);
  EXPECT_EQ(c.resolved["disturbance"]["position"]["unit"], "m");
  EXPECT_EQ(c.resolved["tsp"]["kicks"], -1);
  EXPECT_EQ(c.resolved["outputs"]["keep_solutions"], false);
  EXPECT_EQ(c.maps[0].label, "office-1");
  EXPECT_TRUE(c.disturbance.position_applies(1.5));
  ASSERT_NE(c.disturbance.fractions_for(5), nullptr);
  EXPECT_EQ(c.disturbance.fractions_for(1.5), nullptr);
  const auto again = parse(c.resolved);
  EXPECT_EQ(again.resolved, c.resolved);
}

TEST(SweepConfig, FloatParametersAcceptIntegers) {
  json config = base();
  config["algorithms"] = json::parse(R"([{"label": "B", "planner": "bp", "params": {"boundary": 1, "mu_interior": 1}}])");
  const auto c = parse(config);
  EXPECT_TRUE(c.algorithms[0].params["boundary"].is_number_float());
}

TEST(SweepJobs, EnumerationOrderIdsAndCount) {
  const auto c = parse(base());
  const auto jobs = enumerate_jobs(c);
  ASSERT_EQ(jobs.size(), 3u * (1 + 2 + 2));  // ranges x seeds of each algorithm
  EXPECT_EQ(jobs[0].id, "office-1/d=inf/CPP/seed=1");
  EXPECT_EQ(jobs[1].id, "office-1/d=inf/RDS/seed=1");
  EXPECT_EQ(jobs[2].id, "office-1/d=inf/RDS/seed=2");
  EXPECT_EQ(jobs[5].id, "office-1/d=5/CPP/seed=1");
  EXPECT_EQ(jobs.back().id, "office-1/d=1.5/BP/seed=2");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(jobs[i].index, i);
    ids.insert(jobs[i].id);
  }
  EXPECT_EQ(ids.size(), jobs.size());
  EXPECT_EQ(solution_file_name("dense/d=4/RDS-opt/seed=3"), "dense_d=4_RDS-opt_seed=3.json");
  const auto again = enumerate_jobs(parse(base()));
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(again[i].id, jobs[i].id);
}

TEST(SweepJobs, AMapMayRunAtASubsetOfTheRanges) {
  json config = base();
  config["maps"] = json::parse(R"(["generated:office:1", {"map": "generated:hall:1", "ranges": [1.5, "inf"]}])");
  const auto c = parse(config);
  const auto jobs = enumerate_jobs(c);
  ASSERT_EQ(jobs.size(), (3u + 2u) * 5u);
  EXPECT_EQ(jobs[15].id, "hall-1/d=1.5/CPP/seed=1");  // the map's own order
  EXPECT_EQ(jobs.back().id, "hall-1/d=inf/BP/seed=2");
  EXPECT_EQ(parse(c.resolved).resolved, c.resolved);
  EXPECT_EQ(c.resolved["maps"][0]["ranges"].size(), 3u);
}

TEST(SweepJobs, ShardsPartitionTheJobs) {
  const auto jobs = enumerate_jobs(parse(base()));
  for (const int n : {1, 2, 3, 7, 40}) {
    std::multiset<std::string> seen;
    for (int i = 1; i <= n; ++i)
      for (const auto& j : shard_jobs(jobs, {i, n})) {
        EXPECT_EQ(static_cast<int>(j.index % n), i - 1);
        seen.insert(j.id);
      }
    EXPECT_EQ(seen.size(), jobs.size());
    for (const auto& j : jobs) EXPECT_EQ(seen.count(j.id), 1u);
  }
  EXPECT_TRUE(parse_shard("2/3"));
  EXPECT_EQ(parse_shard("2/3")->index, 2);
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1/2x", "12", "/2", "1/"}) EXPECT_FALSE(parse_shard(bad)) << bad;
}

TEST(SweepJobs, PaperBoundaryTablesReachBpJobsOnly) {
  json config = base();
  config["maps"] = json::parse(R"([{"map": "generated:office:1", "label": "jh"},
                                   {"map": "generated:hall:1", "label": "dense"},
                                   {"map": "generated:maze:1", "label": "own", "bp_boundary": [{"range": 5, "b": 0.7}]}])");
  config["ranges"] = json::parse(R"(["inf", 5, 4, 2])");
  config["algorithms"] = json::parse(R"([{"label": "BP", "planner": "bp"},
                                         {"label": "BP-b", "planner": "bp", "params": {"boundary": 0.25}},
                                         {"label": "RDS", "planner": "rds"}])");
  config["seeds"] = 1;
  std::map<std::string, json> by_id;
  for (const auto& j : enumerate_jobs(parse(config))) by_id[j.id] = j.overrides;
  auto b = [&](const std::string& id) { return by_id.at(id).contains("boundary") ? by_id.at(id)["boundary"] : json(); };
  EXPECT_EQ(b("jh/d=2/BP/seed=1"), 1.0);     // Table 4: d <= 2
  EXPECT_EQ(b("jh/d=4/BP/seed=1"), 1.5);     // d > 2
  EXPECT_EQ(b("jh/d=inf/BP/seed=1"), 1.5);   // inf counts as d > 2
  EXPECT_EQ(b("dense/d=4/BP/seed=1"), 0.5);  // Appendix B
  EXPECT_TRUE(b("dense/d=5/BP/seed=1").is_null());  // BP's own default min(d, 1 m)
  EXPECT_EQ(b("own/d=5/BP/seed=1"), 0.7);
  EXPECT_TRUE(b("own/d=4/BP/seed=1").is_null());
  EXPECT_EQ(b("jh/d=2/BP-b/seed=1"), 0.25);  // the algorithm's own b wins
  EXPECT_TRUE(b("jh/d=2/RDS/seed=1").is_null());
  EXPECT_TRUE(paper_boundary_rules("2p04").empty());
}

TEST(SweepRunsFile, TornLastLineIsDroppedAndRepaired) {
  const auto dir = std::filesystem::temp_directory_path() / ("vigil_sweep_runs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "runs.jsonl";
  const std::string good = "{\"job\":\"a\"}\n{\"job\":\"b\"}\n";
  std::ofstream(path) << good << "{\"job\":\"c\",\"gua";
  auto runs = read_runs(path, false);
  EXPECT_EQ(runs.records.size(), 2u);
  EXPECT_TRUE(runs.torn_tail);
  EXPECT_GT(std::filesystem::file_size(path), good.size());
  runs = read_runs(path, true);
  EXPECT_EQ(std::filesystem::file_size(path), good.size());
  runs = read_runs(path, true);
  EXPECT_FALSE(runs.torn_tail);
  EXPECT_EQ(runs.records.size(), 2u);
  // A whole last line that is not JSON is torn as well; a bad line in the middle is an error.
  std::ofstream(path) << good << "garbage\n";
  EXPECT_TRUE(read_runs(path, false).torn_tail);
  std::ofstream(path) << "{\"job\":\"a\"}\nnot json\n{\"job\":\"b\"}\n";
  EXPECT_THROW(read_runs(path, true), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vigil::sweep
