// From job records to the paper's tables (Faigl et al. 2011): map properties (Table 2), the RDS
// sample sweep (Table 3), GR/LR per range and overall (Tables 5, 6), per-map guards and lengths
// (Tables 9-11), disturbance coverage (Tables 7, 8), time against guards (Fig. 10 data), the
// failures, and the comparison sheet beside the paper's numbers.
#pragma once

#include <compare>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiments/tables/paper.hpp"
#include "experiments/tables/records.hpp"
#include "experiments/tables/table.hpp"

namespace vigil::experiments::tables {

// One instance of the ratio definition: the same map, range (and disk polygon).
struct InstanceKey {
  std::string map_label;
  double range = 0;
  int disk_vertices = 0;
  auto operator<=>(const InstanceKey&) const = default;
};
InstanceKey instance_of(const JobRecord& r);

// Per-instance ratios against CPP on the same instance (ALGORITHMS.md §7): GR = n_g / n_g(CPP),
// LR = L / L(CPP). CPP is deterministic, so when several CPP seeds exist the lowest one is the
// reference.
struct RatioSample {
  const JobRecord* record = nullptr;
  double gr = 0;
  std::optional<double> lr;  // undefined without a tour or when L(CPP) = 0 (one guard)
};
struct Ratios {
  std::map<InstanceKey, const JobRecord*> references;
  std::vector<RatioSample> samples;                 // ok records of instances with a reference
  std::vector<const JobRecord*> without_reference;  // ok records of instances without one
  bool several_reference_seeds = false;
  std::vector<std::string> reference_labels;  // labels of the chosen references (normally just "CPP")
  std::vector<std::string> reference_partitions;  // their params "partition" (normally one)
};
Ratios compute_ratios(const std::vector<JobRecord>& records);

// Display orders: the paper's labels first (CPP, RDS, BP, CPP-opt, RDS-opt, BP-notopt), then the
// others by name; ranges from inf down, as the paper prints them.
std::vector<std::string> algorithm_order(const std::vector<JobRecord>& records);
bool range_before(double a, double b);

// Table 5's cells: mean and sample SD of GR and LR per (range, algorithm). Also Fig. 8's bars.
struct RatioRow {
  double range = 0;
  std::string algorithm;
  Summary gr, lr;
};
std::vector<RatioRow> ratios_by_range(const std::vector<JobRecord>& records, const Ratios& ratios);

struct TableSet {
  std::vector<Table> tables;      // deterministic content: same records => same bytes
  std::vector<Table> timing;      // wall-clock content (Fig. 10 data), kept apart
  std::vector<Table> comparison;  // sections of comparison.md
  std::vector<std::string> comparison_notes;
  std::vector<std::string> skipped;  // "table id: reason" for tables without data
};
// The rule by which the comparison tables' PaperDelta tolerances are chosen, in one sentence for
// a reader (the report prints it above the comparison).
std::string paper_delta_rule();

// `paper` may be null: the comparison then shows our numbers only and says why.
TableSet build_tables(const std::vector<JobRecord>& records, const PaperTables* paper, const std::string& paper_note = "");

}  // namespace vigil::experiments::tables
