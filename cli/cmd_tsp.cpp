// `vigil tsp FILE.tsp`: solves a TSPLIB instance with chained Lin-Kernighan (tsp/chained_lk)
// and reports length, 1-tree lower bound, gap, time and kicks; optionally writes the tour.
#include <cstdio>
#include <string>

#include "cli/cli_common.hpp"
#include "tsp/chained_lk.hpp"
#include "tsp/tsplib.hpp"

namespace vigil::cli {

int run_tsp(const Args& args) {
  return guarded("tsp", [&]() {
    po::options_description options("options");
    options.add_options()("file", po::value<std::string>()->required(), "TSPLIB instance (TYPE: TSP)")(
        "seed", seed_value(), "random seed")(
        "time-limit", po::value<double>()->default_value(0),
        "seconds for the whole solve, set-up included (0: no limit); with the bound on, 80 % go to the "
        "tour and 20 % to the bound's subgradient iterations, plus its one final exact 1-tree")(
        "cpu-clock", "--time-limit counts this process's CPU seconds (as linkern's -t), not wall seconds")(
        "kicks", po::value<long long>()->default_value(-1), "number of kicks (-1: n, as linkern; one per point where nodes coincide)")(
        "mak-morton-from", po::value<int>()->default_value(tsp::kMakMortonFrom),
        "LK moves also grow from their t1 end (Mak-Morton moves) from this level on (0: never; the default is "
        "linkern's, its first level without backtracking)")(
        "mak-morton", "the same as --mak-morton-from 2 (slower, better tours at the same kicks)")(
        "neighbours", po::value<int>()->default_value(tsp::LkOptions{}.neighbours),
        "candidate list size: the nearest per quadrant filled up to this many nearest")(
        "quadrant", po::value<int>()->default_value(tsp::LkOptions{}.quadrant), "candidates per quadrant")(
        "one-way", "keep the candidate lists one-way instead of closing them under symmetry (before 8 and 2 "
                   "became the defaults the lists were 10, 2 and one-way)")(
        "greedy-start", "start from the plain greedy tour instead of the greedy tour over the penalised costs of "
                        "150 subgradient steps (the default since the fourteenth round; README)")(
        "plain-search", "search over the plain costs instead of the penalised costs c + pi_i + pi_j of the penalised "
                        "start (the default since the fifteenth round; README)")(
        "no-bound", "skip the 1-tree lower bound")("json", "print JSON (includes the tour)")(
        "output,o", po::value<std::string>(), "write the tour as a TSPLIB .tour file");
    po::positional_options_description positional;
    positional.add("file", 1);
    po::variables_map vm;
    if (!parse_args(args, "vigil tsp FILE.tsp [--seed S] [--time-limit T [--cpu-clock]] [--kicks K] [--mak-morton-from L] [--neighbours K] [--quadrant Q] [--one-way] [--greedy-start] [--plain-search] [--no-bound] [--json] [-o TOUR]", options,
                    positional, vm))
      return 0;
    const double time_limit = vm["time-limit"].as<double>();
    if (!(time_limit >= 0)) throw UsageError("--time-limit: must be >= 0 seconds");
    const long long kicks = vm["kicks"].as<long long>();
    if (kicks < -1) throw UsageError("--kicks: must be >= 0 (or -1 for n)");

    const int neighbours = vm["neighbours"].as<int>(), quadrant = vm["quadrant"].as<int>();
    if (neighbours < 1) throw UsageError("--neighbours: must be >= 1");
    if (quadrant < 0) throw UsageError("--quadrant: must be >= 0");
    if (vm.count("mak-morton") && !vm["mak-morton-from"].defaulted())
      throw UsageError("--mak-morton and --mak-morton-from: give one of the two (--mak-morton is --mak-morton-from 2)");
    const int mak_morton_from = vm.count("mak-morton") ? 2 : vm["mak-morton-from"].as<int>();
    if (mak_morton_from < 0) throw UsageError("--mak-morton-from: must be >= 0 (0: never)");

    const std::string file = vm["file"].as<std::string>();
    const tsp::TsplibInstance inst = tsp::read_tsplib(file);
    tsp::LkOptions lk;
    lk.seed = vm["seed"].as<Seed>().value;
    lk.kicks = kicks;
    lk.lower_bound = vm.count("no-bound") == 0;
    // One budget for the command: the tour's search counts from before the candidate lists, and
    // the bound's iterations get the rest, so that --time-limit T ends near T (issue 9 item 4).
    lk.time_limit = lk.lower_bound ? 0.8 * time_limit : time_limit;
    lk.bound_time_limit = lk.lower_bound ? 0.2 * time_limit : 0;
    lk.mak_morton_from = mak_morton_from;
    lk.neighbours = neighbours;
    lk.quadrant = quadrant;
    lk.symmetric_candidates = vm.count("one-way") == 0;
    lk.penalised_start = vm.count("greedy-start") == 0;
    lk.penalised_search = vm.count("plain-search") == 0;
    lk.cpu_clock = vm.count("cpu-clock") > 0;
    const tsp::TspResult r = tsp::solve_tsp(inst.cost, lk);
    if (vm.count("output"))
      tsp::write_tour(vm["output"].as<std::string>(), inst.name + ".tour", r.order,
                      "length " + std::to_string(static_cast<long long>(r.length)) + ", vigil tsp seed " +
                          std::to_string(lk.seed));
    if (vm.count("json")) {
      nlohmann::json j;
      j["instance"] = inst.name;
      j["n"] = inst.cost.size();
      j["length"] = r.length;
      j["lower_bound"] = r.lower_bound;
      j["gap_percent"] = r.gap;
      j["seconds"] = r.seconds;
      j["bound_seconds"] = r.bound_seconds;
      j["bound_wait_seconds"] = r.bound_wait_seconds;
      j["kicks"] = r.kicks;
      j["exact"] = r.exact;
      j["seed"] = lk.seed;
      j["tour"] = r.order;
      print_json(j);
    } else {
      std::printf("instance     %s (n = %d)\n", inst.name.c_str(), inst.cost.size());
      std::printf("length       %.10g\n", r.length);
      if (lk.lower_bound) {
        std::printf("lower bound  %.10g (%s)\n", r.lower_bound, r.exact ? "exact, Held-Karp" : "1-tree");
        std::printf("gap          %.3f %%\n", r.gap);
      }
      std::printf("time         %.3f s (bound %.3f s)\n", r.seconds, r.bound_seconds);
      std::printf("kicks        %lld\n", r.kicks);
    }
    return 0;
  });
}

}  // namespace vigil::cli
