// Benchmarks of the tsp/ stage on the TSPLIB set in $VIGIL_SHARED_DIR/tsplib (default
// ../shared): one Google Benchmark per instance with length, gap and bound as counters, and a
// `--quality-table [SEEDS [INSTANCE|all [mm]]]` mode that prints the README's markdown table (median over seeds),
// `--seed-spread [SEEDS [INSTANCE|all]]`: the tour length of every seed and how many reach the optimum,
// and `--variants SEEDS FILE...`: array tour against two-level list, with and without Or-opt.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tsp/chained_lk.hpp"
#include "tsp/one_tree.hpp"
#include "tsp/tsplib.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vigil::tsp;

fs::path tsplib_dir() {
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  return fs::path(env != nullptr ? env : "../shared") / "tsplib";
}

struct Known {
  std::string name;
  int n;
  double optimum;
};

// optima.csv: name,n,optimum (header line first). Sorted by n, then name.
std::vector<Known> read_optima() {
  std::vector<Known> out;
  std::ifstream in(tsplib_dir() / "optima.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string name, n, opt;
    if (std::getline(ss, name, ',') && std::getline(ss, n, ',') && std::getline(ss, opt, ','))
      out.push_back({name, std::stoi(n), std::stod(opt)});
  }
  std::sort(out.begin(), out.end(), [](const Known& a, const Known& b) { return a.n != b.n ? a.n < b.n : a.name < b.name; });
  return out;
}

void bm_chained_lk(benchmark::State& state, Known known) {
  const fs::path file = tsplib_dir() / (known.name + ".tsp");
  if (!fs::exists(file)) {
    state.SkipWithError(("missing " + file.string() + " (set VIGIL_SHARED_DIR)").c_str());
    return;
  }
  const TsplibInstance inst = read_tsplib(file.string());
  LkOptions options;
  options.lower_bound = false;
  TspResult r;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    options.seed = seed++;
    r = solve_tsp(inst.cost, options);
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["n"] = known.n;
  state.counters["length"] = r.length;
  state.counters["gap_opt_pct"] = 100.0 * (r.length - known.optimum) / known.optimum;
  state.counters["kicks"] = static_cast<double>(r.kicks);
}

void bm_one_tree(benchmark::State& state, Known known) {
  const fs::path file = tsplib_dir() / (known.name + ".tsp");
  if (!fs::exists(file)) {
    state.SkipWithError(("missing " + file.string() + " (set VIGIL_SHARED_DIR)").c_str());
    return;
  }
  const TsplibInstance inst = read_tsplib(file.string());
  OneTreeBound b;
  for (auto _ : state) {
    b = one_tree_bound(inst.cost, OneTreeOptions{known.optimum, {}, 3000, 1.0});
    benchmark::DoNotOptimize(b.bound);
  }
  state.counters["lower_bound"] = b.bound;
  state.counters["bound_pct_of_opt"] = 100.0 * b.bound / known.optimum;
  state.counters["iterations"] = b.iterations;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// linkern reference rows from anchors/tsp/SUMMARY.md: instance -> (median gap %, median wall s).
std::map<std::string, std::pair<double, double>> linkern_reference() {
  std::map<std::string, std::pair<double, double>> ref;
  std::ifstream in(tsplib_dir().parent_path() / "anchors" / "tsp" / "SUMMARY.md");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) cells.push_back(cell);
    if (cells.size() < 6) continue;
    try {
      std::string name = cells[0];
      name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
      ref[name] = {std::stod(cells[3]), std::stod(cells[5])};
    } catch (const std::exception&) {
    }
  }
  return ref;
}

int quality_table(int seeds, const std::string& only, int mak_morton_from) {
  const auto optima = read_optima();
  if (optima.empty()) {
    std::fprintf(stderr, "no %s (set VIGIL_SHARED_DIR)\n", (tsplib_dir() / "optima.csv").string().c_str());
    return 1;
  }
  const auto ref = linkern_reference();
  std::printf("| instance | n | optimum | median gap %% | max gap %% | median wall s | median cpu s | linkern median gap %% | linkern median wall s | wall ratio | 1-tree bound %% of opt |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Known& k : optima) {
    if (!only.empty() && k.name != only) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const TsplibInstance inst = read_tsplib((tsplib_dir() / (k.name + ".tsp")).string());
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> gaps, walls, cpus;
    double bound = 0;
    for (int s = 1; s <= seeds; ++s) {
      LkOptions o;
      o.seed = static_cast<std::uint64_t>(s);
      o.lower_bound = s == 1;  // the bound does not depend on the seed much; computed once
      o.mak_morton_from = mak_morton_from;
      const std::clock_t c0 = std::clock();
      const TspResult r = solve_tsp(inst.cost, o);
      // CPU time of the search alone: the process clock counts the bound's thread too (seed 1
      // only, so subtract nothing for seeds > 1; for seed 1 its wall time r.bound_seconds, about
      // its CPU time with a core of its own, is removed).
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC - (s == 1 ? r.bound_seconds : 0.0);
      cpus.push_back(cpu);
      if (s == 1) bound = r.lower_bound;
      gaps.push_back(100.0 * (r.length - k.optimum) / k.optimum);
      walls.push_back(r.seconds + read_s);  // like linkern's wall: input + candidates + start + LK
    }
    const double wall = median(walls);
    const auto it = ref.find(k.name);
    char lk_gap[32] = "-", lk_wall[32] = "-", ratio[32] = "-";
    if (it != ref.end()) {
      std::snprintf(lk_gap, sizeof lk_gap, "%.3f", it->second.first);
      std::snprintf(lk_wall, sizeof lk_wall, "%.2f", it->second.second);
      std::snprintf(ratio, sizeof ratio, "%.2f", wall / std::max(it->second.second, 0.005));
    }
    std::printf("| %s | %d | %.0f | %.3f | %.3f | %.3f | %.3f | %s | %s | %s | %.2f |\n", k.name.c_str(), k.n, k.optimum,
                median(gaps), *std::max_element(gaps.begin(), gaps.end()), wall, median(cpus), lk_gap, lk_wall, ratio,
                100.0 * bound / k.optimum);
    std::fflush(stdout);
  }
  return 0;
}

// One line per instance: the tour length for each seed 1..SEEDS (default budget, no bound), how
// many seeds reach the optimum, and the spread of the gap. The tests check a gap bound that holds
// for every seed (tests/tsp_solver_test.cpp); the spread is reported here instead.
int seed_spread(int seeds, const std::string& only) {
  const auto optima = read_optima();
  if (optima.empty()) {
    std::fprintf(stderr, "no %s (set VIGIL_SHARED_DIR)\n", (tsplib_dir() / "optima.csv").string().c_str());
    return 1;
  }
  std::printf("| instance | n | optimum | length per seed 1..%d | seeds at optimum | min gap %% | max gap %% |\n", seeds);
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const Known& k : optima) {
    if (!only.empty() && k.name != only) continue;
    const TsplibInstance inst = read_tsplib((tsplib_dir() / (k.name + ".tsp")).string());
    std::string lengths;
    int at_optimum = 0;
    double min_gap = INFINITY, max_gap = -INFINITY;
    for (int s = 1; s <= seeds; ++s) {
      LkOptions o;
      o.seed = static_cast<std::uint64_t>(s);
      o.lower_bound = false;
      const TspResult r = solve_tsp(inst.cost, o);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.0f", s == 1 ? "" : " ", r.length);
      lengths += buf;
      at_optimum += r.length == k.optimum;
      const double gap = 100.0 * (r.length - k.optimum) / k.optimum;
      min_gap = std::min(min_gap, gap), max_gap = std::max(max_gap, gap);
    }
    std::printf("| %s | %d | %.0f | %s | %d/%d | %.3f | %.3f |\n", k.name.c_str(), k.n, k.optimum, lengths.c_str(),
                at_optimum, seeds, min_gap, max_gap);
    std::fflush(stdout);
  }
  return 0;
}

// bm_tsp --variants SEEDS FILE...: each TSPLIB file solved (n kicks, no bound) as the array tour,
// the two-level list, and each with Or-opt, seeds 1..SEEDS in turn, printing the process CPU
// seconds of each solve and the length: the measurements behind kTwoLevelFrom and or_opt's default.
int variants(int seeds, const std::vector<std::string>& files) {
  std::printf("| instance | n | variant | median CPU s | median length | lengths per seed |\n|---|---:|---|---:|---:|---|\n");
  for (const std::string& file : files) {
    const TsplibInstance inst = read_tsplib(file);
    struct Variant {
      const char* name;
      int two_level_from;
      bool or_opt;
    };
    const Variant list[] = {{"array", 1 << 30, false}, {"two-level", 13, false}, {"array + Or-opt", 1 << 30, true},
                            {"two-level + Or-opt", 13, true}};
    std::vector<std::vector<double>> cpu(4), len(4);
    for (int seed = 1; seed <= seeds; ++seed)
      for (int v = 0; v < 4; ++v) {
        LkOptions o;
        o.seed = static_cast<std::uint64_t>(seed);
        o.lower_bound = false;
        o.two_level_from = list[v].two_level_from;
        o.or_opt = list[v].or_opt;
        const std::clock_t c0 = std::clock();
        const TspResult r = solve_tsp(inst.cost, o);
        cpu[v].push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
        len[v].push_back(r.length);
      }
    for (int v = 0; v < 4; ++v) {
      std::string per;
      for (double l : len[v]) {
        if (!per.empty()) per += ' ';
        per += std::to_string(static_cast<long long>(l));
      }
      std::printf("| %s | %d | %s | %.2f | %.0f | %s |\n", inst.name.c_str(), inst.cost.size(), list[v].name, median(cpu[v]),
                  median(len[v]), per.c_str());
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // bm_tsp --quality-table [SEEDS [INSTANCE|all [mm]]]: mm grows Mak-Morton moves from level 2 on
  // (LkOptions::mak_morton_from; without it, the default level).
  if (argc >= 2 && std::strcmp(argv[1], "--quality-table") == 0) {
    const int seeds = argc >= 3 ? std::atoi(argv[2]) : 5;
    const std::string only = argc >= 4 && std::strcmp(argv[3], "all") != 0 ? argv[3] : "";
    return quality_table(seeds > 0 ? seeds : 5, only,
                         argc >= 5 && std::strcmp(argv[4], "mm") == 0 ? 2 : LkOptions{}.mak_morton_from);
  }
  // bm_tsp --seed-spread [SEEDS [INSTANCE|all]]: tour length per seed, seeds at the optimum.
  if (argc >= 2 && std::strcmp(argv[1], "--seed-spread") == 0) {
    const int seeds = argc >= 3 ? std::atoi(argv[2]) : 5;
    const std::string only = argc >= 4 && std::strcmp(argv[3], "all") != 0 ? argv[3] : "";
    return seed_spread(seeds > 0 ? seeds : 5, only);
  }
  if (argc >= 4 && std::strcmp(argv[1], "--variants") == 0) {
    const int seeds = std::atoi(argv[2]);
    return variants(seeds > 0 ? seeds : 1, std::vector<std::string>(argv + 3, argv + argc));
  }
  for (const Known& k : read_optima()) {
    benchmark::RegisterBenchmark(("chained_lk/" + k.name).c_str(), bm_chained_lk, k)->Unit(benchmark::kMillisecond)->Iterations(3);
    benchmark::RegisterBenchmark(("one_tree/" + k.name).c_str(), bm_one_tree, k)->Unit(benchmark::kMillisecond)->Iterations(1);
  }
  if (read_optima().empty()) {
    benchmark::RegisterBenchmark("chained_lk/missing_shared_data", [](benchmark::State& state) {
      state.SkipWithError("no tsplib/optima.csv under VIGIL_SHARED_DIR (default ../shared)");
      for (auto _ : state) {
      }
    });
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
