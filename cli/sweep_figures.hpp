// What `vigil tables` and `vigil report` share: the paper's tables chosen from --paper-dir or
// VIGIL_SHARED_DIR, and the charts of a sweep drawn from its records (Fig. 8 GR/LR bars per
// range, Fig. 10 placement time against guards).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/cli_common.hpp"
#include "experiments/draw/draw.hpp"
#include "experiments/tables/tables.hpp"

namespace vigil::cli {

// --paper-dir DIR (UsageError when it holds no paper tables), else $VIGIL_SHARED_DIR/paper;
// `note` says why there are none.
struct PaperChoice {
  std::optional<experiments::tables::PaperTables> tables;
  std::string note;
};
void add_paper_dir_option(po::options_description& options);
PaperChoice choose_paper_tables(const po::variables_map& vm);

// Fig. 8: GR (or LR) bars per range, one per algorithm, with ± sample SD.
experiments::draw::BarChart ratio_chart(const std::vector<experiments::tables::RatioRow>& rows, bool length);

// Fig. 10: guard placement time (timing_s.plan, wall clock) against guards, one series per
// algorithm; nullopt when no record has a positive time and guard count (log axes).
std::optional<experiments::draw::ScatterChart> time_vs_guards_chart(const std::vector<experiments::JobRecord>& records);

}  // namespace vigil::cli
