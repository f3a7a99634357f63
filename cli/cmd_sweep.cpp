// vigil sweep CONFIG [--maps-dir DIR] [--out DIR] [-j N] [--shard I/N] [--resume]
// vigil merge OUT DIR...
// The experiment runner (experiments/sweep/README.md): every job of a config into OUT/runs.jsonl,
// and the union of shard outputs.
#include <cmath>
#include <filesystem>

#include "cli/cli_common.hpp"
#include "experiments/sweep/runner.hpp"

namespace vigil::cli {

int run_sweep(const Args& args) {
  return guarded("sweep", [&] {
    po::options_description options("vigil sweep");
    po::positional_options_description positional;
    options.add_options()("config", po::value<std::string>()->required(), "sweep config (configs/SCHEMA.md)")(
        "maps-dir", po::value<std::string>(),
        "directory of the config's relative map paths (default: $VIGIL_MAPS_DIR, $VIGIL_SHARED_DIR/maps, or "
        "../shared/maps beside the source tree)")(
        "out,o", po::value<std::string>(), "output directory (default: results/CONFIG_STEM)")(
        "jobs,j", po::value<int>()->default_value(1), "worker processes")(
        "shard", po::value<std::string>(), "run only shard I of N (jobs whose index mod N is I-1)")(
        "resume", po::bool_switch(), "continue the sweep in --out: skip jobs already recorded")(
        "quiet,q", po::bool_switch(), "no progress on stderr")(
        "dry-run", po::bool_switch(), "validate the config and count its jobs; run nothing")(
        "job-timeout", po::value<double>()->default_value(0),
        "seconds per job before it is killed and recorded as failed (0: none; makes results machine-dependent)");
    positional.add("config", 1);
    po::variables_map vm;
    if (!parse_args(args,
                    "vigil sweep CONFIG [--maps-dir DIR] [--out DIR] [-j N] [--shard I/N] [--resume]\n"
                    "Runs every (map, range, algorithm, seed) job of CONFIG; one JSON record per job in OUT/runs.jsonl.",
                    options, positional, vm))
      return 0;
    sweep::SweepOptions o;
    o.config = vm["config"].as<std::string>();
    o.maps_dir = vm.count("maps-dir") ? std::filesystem::path(vm["maps-dir"].as<std::string>()) : sweep::default_maps_dir();
    o.out_dir = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                                : std::filesystem::path("results") / o.config.stem();
    o.workers = vm["jobs"].as<int>();
    if (o.workers < 1 || o.workers > 1024) throw UsageError("-j: expected between 1 and 1024 worker processes");
    if (vm.count("shard")) {
      o.shard = sweep::parse_shard(vm["shard"].as<std::string>());
      if (!o.shard) throw UsageError("--shard: expected I/N with 1 <= I <= N, got '" + vm["shard"].as<std::string>() + "'");
    }
    o.resume = vm["resume"].as<bool>();
    o.progress = !vm["quiet"].as<bool>();
    o.command_line = "vigil sweep";
    for (const auto& a : args) o.command_line += " " + a;
    o.dry_run = vm["dry-run"].as<bool>();
    o.job_timeout = vm["job-timeout"].as<double>();
    if (!(o.job_timeout >= 0) || !std::isfinite(o.job_timeout)) throw UsageError("--job-timeout: expected seconds >= 0");
    const auto summary = sweep::run_sweep(o);
    if (o.dry_run) {
      std::cout << o.config.string() << ": valid, " << summary.jobs << " jobs" << (o.shard ? " in this shard" : "") << "\n";
      return 0;
    }
    std::cout << "sweep: " << summary.ran << " jobs run, " << summary.failed << " failed, " << summary.skipped
              << " already recorded, of " << summary.jobs << (o.shard ? " in this shard" : "") << " -> "
              << (o.out_dir / "runs.jsonl").string() << "\n";
    return 0;
  });
}

int run_merge(const Args& args) {
  return guarded("merge", [&] {
    po::options_description options("vigil merge");
    po::positional_options_description positional;
    options.add_options()("out", po::value<std::string>()->required(), "merged output directory")(
        "dirs", po::value<std::vector<std::string>>()->multitoken(), "sweep output directories (shards)");
    positional.add("out", 1).add("dirs", -1);
    po::variables_map vm;
    if (!parse_args(args, "vigil merge OUT DIR...\nCombines the runs.jsonl of shard outputs of one config into OUT.",
                    options, positional, vm))
      return 0;
    if (!vm.count("dirs")) throw UsageError("expected at least one DIR to merge");
    std::vector<std::filesystem::path> dirs;
    for (const auto& d : vm["dirs"].as<std::vector<std::string>>()) dirs.emplace_back(d);
    const std::filesystem::path out = vm["out"].as<std::string>();
    const auto summary = sweep::merge_outputs(out, dirs);
    std::cout << "merge: " << summary.records << " records (" << summary.duplicates << " duplicates dropped) of "
              << summary.expected << " jobs in the config -> " << (out / "runs.jsonl").string() << "\n";
    return 0;
  });
}

}  // namespace vigil::cli
