// Google Benchmark: one full planners::plan_guards run (planner, optional Part IV reduction, exact
// coverage verification) per iteration, on the paper's instances dense (d = 4, BP b = 0.5) and
// potholes (d = 2, b = 1) from VIGIL_SHARED_DIR (default ../shared), and on a generated map.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/pipeline/pipeline.hpp"
#include "planners/registry.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vigil;

// One benchmark instance: a map, the range d, the planner and its parameter overrides.
struct Case {
  std::string map_label;  // used in the benchmark name
  std::string map_spec;   // path under maps_dir or "generated:KIND:SEED"
  double range;
  std::string label;  // planner label in the benchmark name, e.g. "rds_m25_reduce"
  std::string algorithm;
  nlohmann::json overrides;
};

// Maps are loaded once, on first use by a benchmark, so that a --benchmark_filter that selects
// one map does not pay for loading (and building the visibility index of) the others.
const experiments::Environment& environment(const std::string& spec, const fs::path& maps_dir) {
  static std::map<std::string, std::unique_ptr<experiments::Environment>> cache;
  auto& slot = cache[spec];
  if (!slot)
    slot = std::make_unique<experiments::Environment>(
        experiments::load_environment(spec, maps_dir, {experiments::kPaperRelevance, 0.0}));
  return *slot;
}

void plan(benchmark::State& state, const Case* c, const fs::path* maps_dir) {
  if (c->map_spec.rfind("generated:", 0) != 0 && !fs::exists(*maps_dir / c->map_spec)) {
    state.SkipWithError(("missing " + (*maps_dir / c->map_spec).string() + " (set VIGIL_SHARED_DIR)").c_str());
    return;
  }
  const experiments::Environment* env = nullptr;
  try {
    env = &environment(c->map_spec, *maps_dir);
  } catch (const std::exception& e) {
    state.SkipWithError(("cannot load " + c->map_spec + ": " + e.what()).c_str());
    return;
  }
  const planners::PlannerInput input{env->workspace, *env->index, geometry::RangeModel{c->range, 24}, c->overrides, 1};
  std::size_t guards = 0;
  for (auto _ : state) {
    try {
      // A fixed seed: every iteration and every run does exactly the same work, so that times
      // are comparable between commits.
      const auto result = planners::plan_guards(c->algorithm, input);
      guards = result.placement.guards.size();
      benchmark::DoNotOptimize(result.placement.guards.data());
    } catch (const std::exception& e) {
      state.SkipWithError((c->label + " failed: " + e.what()).c_str());
      return;
    }
  }
  state.counters["guards"] = static_cast<double>(guards);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  struct Instance {
    std::string label, spec;
    double range, boundary;
  };
  // The paper's Figs. 11-12 settings. The generated office is there so that the suite measures
  // something on a machine without ../shared; d = 4 gives it a few dozen guards.
  const std::vector<Instance> instances = {{"dense", "dense.txt", 4.0, 0.5},
                                           {"potholes", "potholes.txt", 2.0, 1.0},
                                           {"office1", "generated:office:1", 4.0, 1.0}};
  for (const auto& in : instances) {
    out.push_back({in.label, in.spec, in.range, "cpp", "cpp", nlohmann::json::object()});
    out.push_back({in.label, in.spec, in.range, "cpp_reduce", "cpp", {{"reduce", true}}});
    out.push_back({in.label, in.spec, in.range, "rds_m25", "rds", {{"samples", 25}}});
    out.push_back({in.label, in.spec, in.range, "rds_m25_reduce", "rds", {{"samples", 25}, {"reduce", true}}});
    out.push_back({in.label, in.spec, in.range, "bp", "bp", {{"boundary", in.boundary}}});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  static const fs::path maps_dir = (env ? fs::path(env) : fs::path("../shared")) / "maps";
  if (!fs::is_directory(maps_dir))
    std::cerr << "note: " << maps_dir << " not found; dense/potholes cases are skipped, generated maps still run\n";
  static const std::vector<Case> all = cases();
  for (const Case& c : all) {
    const std::string d = std::to_string(static_cast<int>(c.range));
    benchmark::RegisterBenchmark(("plan/" + c.label + "/" + c.map_label + "/d=" + d).c_str(), plan, &c, &maps_dir)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
