// Google Benchmark: visibility queries (d = inf, 5, 2) and the RDS-style subtraction loop on the
// shared maps (dense, potholes, Iron Harvest) found through VIGIL_SHARED_DIR (default ../shared),
// or on generated maps when that folder is absent. Time is per query / per subtraction.
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "common/random.hpp"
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
  std::vector<Point> queries;  // 1000 points of W, uniform in the bounding box, seed 42
};

Fixture make_fixture(const std::string& name, const Map& map) {
  Fixture f{name, make_workspace(map), nullptr, {}};
  f.index = std::make_unique<VisibilityIndex>(f.workspace.polygons);
  const BBox box = f.workspace.region.bbox();
  Rng rng(42);
  while (f.queries.size() < 1000) {
    const Point p{rng.uniform(box.xmin, box.xmax), rng.uniform(box.ymin, box.ymax)};
    if (f.workspace.region.locate(p) > 0) f.queries.push_back(p);
  }
  return f;
}

void visibility_query(benchmark::State& state, const Fixture* f, double range) {
  const RangeModel model{range, 24};
  std::size_t i = 0, vertices = 0;
  for (auto _ : state) {
    const Ring ring = f->index->visible(f->queries[i], model);
    vertices += ring.size();
    benchmark::DoNotOptimize(ring.data());
    i = (i + 1) % f->queries.size();
  }
  state.counters["vertices"] = benchmark::Counter(static_cast<double>(vertices), benchmark::Counter::kAvgIterations);
}

// As RDS does: U <- U \ visible(W, d, p) for 1000 points; one iteration is the whole loop.
void subtraction_loop(benchmark::State& state, const Fixture* f, double range) {
  const RangeModel model{range, 24};
  std::vector<Region> regions;
  for (Point p : f->queries) regions.push_back(Region::from_ring(f->index->visible(p, model)));
  double left = 0;
  for (auto _ : state) {
    Region uncovered = f->workspace.region;
    for (const Region& r : regions) uncovered.subtract(r);
    left = uncovered.area();
  }
  state.counters["subtractions"] = 1000;
  state.counters["uncovered_m2"] = left;
  state.counters["us_per_subtraction"] =
      benchmark::Counter(1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
                         benchmark::Counter::kIs1000);
}

// The same loop with CGAL's exact Polygon_set_2 (EPEC), the alternative region backend measured
// for the README's comparison (vigil uses Clipper on an integer grid, geometry/region).
void subtraction_loop_cgal(benchmark::State& state, const Fixture* f, double range) {
  using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
  using Polygon = CGAL::Polygon_2<Epeck>;
  auto to_polygon = [](const Ring& ring) {
    Polygon polygon;
    for (Point p : ring) polygon.push_back(Epeck::Point_2(p.x, p.y));
    if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
    return polygon;
  };
  CGAL::Polygon_set_2<Epeck> workspace;
  for (const auto& part : f->workspace.polygons) {
    CGAL::Polygon_with_holes_2<Epeck> pwh(to_polygon(part.outer));
    for (const Ring& h : part.holes) {
      Polygon hole = to_polygon(h);
      hole.reverse_orientation();
      pwh.add_hole(hole);
    }
    workspace.join(pwh);
  }
  const RangeModel model{range, 24};
  std::vector<Polygon> regions;
  for (Point p : f->queries) {
    Polygon polygon = to_polygon(f->index->visible(p, model));
    if (polygon.is_simple()) regions.push_back(polygon);
  }
  const auto count = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    auto uncovered = workspace;
    for (std::size_t i = 0; i < count && i < regions.size(); ++i) uncovered.difference(regions[i]);
    benchmark::DoNotOptimize(uncovered.number_of_polygons_with_holes());
  }
  state.counters["subtractions"] = static_cast<double>(std::min(count, regions.size()));
  state.counters["us_per_subtraction"] =
      benchmark::Counter(static_cast<double>(std::min(count, regions.size())),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
                         benchmark::Counter::kIs1000);
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  const fs::path shared = env ? fs::path(env) : fs::path("../shared");
  static std::vector<std::unique_ptr<Fixture>> fixtures;
  if (fs::is_directory(shared / "maps")) {
    std::vector<std::pair<std::string, fs::path>> files = {{"dense", shared / "maps/dense.txt"},
                                                           {"potholes", shared / "maps/potholes.txt"}};
    std::vector<fs::path> iron;
    for (const auto& e : fs::directory_iterator(shared / "maps/ironharvest"))
      if (e.path().extension() == ".txt") iron.push_back(e.path());
    std::sort(iron.begin(), iron.end());
    for (const auto& p : iron) files.emplace_back(p.stem().string(), p);
    for (const auto& [name, path] : files) fixtures.push_back(std::make_unique<Fixture>(make_fixture(name, load_map(path))));
  } else {
    std::cerr << "note: " << shared << " not found; benchmarking generated maps\n";
    for (const std::string kind : {"office", "hall", "maze"})
      fixtures.push_back(std::make_unique<Fixture>(make_fixture(kind, resolve_map("generated:" + kind + ":1"))));
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& f : fixtures) {
    for (double d : {inf, 5.0, 2.0}) {
      const std::string label = std::isinf(d) ? "inf" : std::to_string(static_cast<int>(d));
      benchmark::RegisterBenchmark(("visibility/" + f->name + "/d=" + label).c_str(), visibility_query, f.get(), d)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  for (const auto& f : fixtures)
    if (f->name == "potholes" || f->name == "dense" || f->name == "rus06_smoothed" || f->name == "office")
      benchmark::RegisterBenchmark(("subtract_loop/" + f->name + "/d=2").c_str(), subtraction_loop, f.get(), 2.0)
          ->Unit(benchmark::kMillisecond);
  for (const auto& f : fixtures)
    if (f->name == "potholes" || f->name == "office")
      benchmark::RegisterBenchmark(("subtract_loop_cgal_epec/" + f->name + "/d=2").c_str(), subtraction_loop_cgal,
                                   f.get(), 2.0)
          ->Arg(100)
          ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
