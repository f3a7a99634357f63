// Google Benchmark: map validation and the Algorithm 1 polygon filter on the Iron Harvest maps
// (VIGIL_SHARED_DIR, default ../shared), or on generated maps when that folder is absent.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "geometry/map/filter.hpp"
#include "geometry/map/map_source.hpp"

namespace {

using namespace vigil::geometry;

void validation(benchmark::State& state, const Map* map) {
  for (auto _ : state) validate_map(*map, map->name);
  state.counters["vertices"] = map_info(*map).vertices;
}

void filter(benchmark::State& state, const Map* map, double r) {
  int after = 0;
  for (auto _ : state) {
    FilterReport report;
    benchmark::DoNotOptimize(filter_map(*map, {r}, &report));
    after = report.vertices_after;
  }
  state.counters["vertices_before"] = map_info(*map).vertices;
  state.counters["vertices_after"] = after;
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  const fs::path maps = (env ? fs::path(env) : fs::path("../shared")) / "maps";
  static std::vector<Map> loaded;
  if (fs::is_directory(maps / "ironharvest")) {
    std::vector<fs::path> files{maps / "dense.txt", maps / "potholes.txt"};
    for (const auto& e : fs::directory_iterator(maps / "ironharvest")) files.push_back(e.path());
    std::sort(files.begin() + 2, files.end());
    for (const auto& f : files) loaded.push_back(load_map(f));
  } else {
    std::cerr << "note: " << maps << " not found; benchmarking generated maps\n";
    for (const std::string kind : {"office", "hall", "maze"}) loaded.push_back(resolve_map("generated:" + kind + ":1"));
  }
  for (const Map& m : loaded) {
    benchmark::RegisterBenchmark(("validate/" + m.name).c_str(), validation, &m)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("filter_r0.05/" + m.name).c_str(), filter, &m, 0.05)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
