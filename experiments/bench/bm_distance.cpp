// Google Benchmark: the all-pairs guard distance matrix of ALGORITHMS.md §7 (roadmap, Dijkstra,
// guard visibility, combination) for N = 200, 1000, 2000 guards uniform in W, on the shared maps
// potholes and dense (VIGIL_SHARED_DIR, default ../shared) or on generated maps when absent.
// One iteration builds the whole matrix; counters give the split of the last build.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "common/random.hpp"
#include "distance/guard_distances.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/map/map_source.hpp"
#include "geometry/visibility/visibility.hpp"

namespace {

using namespace vigil;
using namespace vigil::geometry;

struct Fixture {
  std::string name;
  Workspace workspace;
  std::unique_ptr<VisibilityIndex> index;
};

std::vector<Point> uniform_guards(const Workspace& w, int n, std::uint64_t seed) {
  const BBox box = w.region.bbox();
  Rng rng(seed);
  std::vector<Point> guards;
  while (static_cast<int>(guards.size()) < n) {
    const Point p{rng.uniform(box.xmin, box.xmax), rng.uniform(box.ymin, box.ymax)};
    if (w.region.locate(p) > 0) guards.push_back(p);
  }
  return guards;
}

void all_pairs(benchmark::State& state, const Fixture* f, bool pruning) {
  const auto guards = uniform_guards(f->workspace, static_cast<int>(state.range(0)), 42);
  distance::DistanceTimings t;
  std::size_t nodes = 0, edges = 0;
  for (auto _ : state) {
    const distance::GuardDistances d(f->index->mesh(), guards, {pruning});
    benchmark::DoNotOptimize(d.matrix().data().data());
    t = d.timings();
    nodes = d.nodes().size();
    edges = d.roadmap_edges();
  }
  state.counters["roadmap_s"] = t.roadmap_s;
  state.counters["dijkstra_s"] = t.dijkstra_s;
  state.counters["guards_s"] = t.guards_s;
  state.counters["matrix_s"] = t.matrix_s;
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["edges"] = static_cast<double>(edges);
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  const fs::path shared = env ? fs::path(env) : fs::path("../shared");
  std::vector<std::unique_ptr<Fixture>> fixtures;
  auto add = [&](const std::string& name, const Map& map) {
    auto f = std::make_unique<Fixture>(Fixture{name, make_workspace(map), nullptr});
    f->index = std::make_unique<VisibilityIndex>(f->workspace.polygons);
    fixtures.push_back(std::move(f));
  };
  if (fs::is_directory(shared / "maps")) {
    add("potholes", resolve_map((shared / "maps/potholes.txt").string()));
    add("dense", resolve_map((shared / "maps/dense.txt").string()));
  } else {
    std::cerr << "note: " << shared << " not found; benchmarking generated maps\n";
    add("hall", resolve_map("generated:hall:1"));
    add("office", resolve_map("generated:office:1"));
  }
  for (const auto& f : fixtures) {
    benchmark::RegisterBenchmark(("distance_matrix/" + f->name).c_str(), all_pairs, f.get(), true)
        ->Arg(200)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("distance_matrix_unpruned/" + f->name).c_str(), all_pairs, f.get(), false)
        ->Arg(1000)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
