// `vigil params [--markdown]`: every planner's parameters from their one declaration
// (planners/params.hpp): name, type and allowed values, default, meaning. configs/SCHEMA.md
// embeds the Markdown form, and a test checks that it is current.
#include <iostream>

#include "cli/cli_common.hpp"
#include "planners/registry.hpp"

namespace vigil::cli {

int run_params(const Args& args) {
  return guarded("params", [&]() {
    po::options_description options("options");
    options.add_options()("markdown", "print the Markdown table that configs/SCHEMA.md embeds");
    po::positional_options_description positional;
    po::variables_map vm;
    if (!parse_args(args, "vigil params [--markdown]", options, positional, vm)) return 0;
    std::cout << (vm.count("markdown") ? planners::params_markdown() : planners::params_help());
    return 0;
  });
}

}  // namespace vigil::cli
