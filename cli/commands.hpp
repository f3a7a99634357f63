// The subcommands of the `vigil` executable. Each takes the arguments after its own name and
// returns the process exit code; main.cpp maps a command name to one of these.
#pragma once

#include <string>
#include <vector>

namespace vigil::cli {

using Args = std::vector<std::string>;

int run_map(const Args& args);         // map info | filter | generate   (cmd_map.cpp)
int run_visibility(const Args& args);  // cmd_visibility.cpp
int run_coverage(const Args& args);    // cmd_coverage.cpp
int run_place(const Args& args);       // cmd_place.cpp
int run_plan(const Args& args);        // cmd_plan.cpp
int run_tsp(const Args& args);         // cmd_tsp.cpp
int run_tour(const Args& args);        // cmd_tour.cpp
int run_tables(const Args& args);      // cmd_tables.cpp
int run_draw(const Args& args);        // cmd_draw.cpp
int run_report(const Args& args);      // cmd_report.cpp
int run_sweep(const Args& args);       // cmd_sweep.cpp
int run_merge(const Args& args);       // cmd_sweep.cpp
int run_params(const Args& args);      // cmd_params.cpp
int run_bench(const Args& args);       // record | trend: the benchmark history (cmd_bench.cpp)

}  // namespace vigil::cli
