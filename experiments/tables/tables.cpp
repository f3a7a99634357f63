#include "experiments/tables/tables.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <tuple>

namespace vigil::experiments::tables {

namespace {

// The paper's method names (Table 6), in its order.
const std::vector<std::string>& paper_labels() {
  static const std::vector<std::string> labels = {"CPP", "RDS", "BP", "CPP-opt", "RDS-opt", "BP-notopt"};
  return labels;
}

constexpr int kRatioDecimals = 2;     // as printed in Tables 3, 5, 6
constexpr int kCoverageDecimals = 2;  // Tables 7, 8
constexpr int kValueDecimals = 1;     // guards and lengths averaged over runs (Tables 9-11)

std::string sanitize(const std::string& label) {
  std::string out;
  for (char c : label) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out;
}

std::string json_cell(const nlohmann::json& v) {
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fixed(v.get<double>(), 2);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string percent_label(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "d%g%%", fraction * 100.0);
  return buffer;
}

std::string count_range(const std::set<int>& counts) {
  if (counts.empty()) return "";
  if (counts.size() == 1) return std::to_string(*counts.begin());
  return std::to_string(*counts.begin()) + "-" + std::to_string(*counts.rbegin());
}

std::size_t algorithm_rank(const std::vector<std::string>& order, const std::string& label) {
  return static_cast<std::size_t>(std::find(order.begin(), order.end(), label) - order.begin());
}

std::vector<double> ranges_of(const std::vector<JobRecord>& records) {
  std::set<double> set;
  for (const auto& r : records) set.insert(r.range);
  std::vector<double> out(set.begin(), set.end());
  std::sort(out.begin(), out.end(), range_before);
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

// Which primal convex partition (params "partition", ALGORITHMS.md §3) the CPP runs used: every
// CPP count, and so every GR and LR, depends on it.
std::string partition_note(const std::vector<std::string>& partitions, const std::string& who) {
  if (partitions.empty()) return "";
  if (partitions.size() == 1) return " " + who + " used partition=" + partitions.front() + ".";
  return " " + who + " mixes partitions (" + joined(partitions) + "): its ratios are not like for like.";
}

std::string reference_note(const Ratios& ratios) {
  std::string note =
      "GR = guards / guards(CPP), LR = length / length(CPP), CPP (planner cpp, reduce off) on the same map and range; "
      "mean and sample SD (n - 1) of the per-instance ratios (NOTES.md §3).";
  if (ratios.several_reference_seeds)
    note += " Several CPP seeds exist for some instances: CPP is deterministic, the lowest seed is the reference.";
  if (ratios.reference_labels.size() > 1) {
    note += " More than one label qualifies as the CPP reference (";
    for (std::size_t i = 0; i < ratios.reference_labels.size(); ++i) note += (i ? ", " : "") + ratios.reference_labels[i];
    note += "); per instance the lowest seed, then the job id, decides.";
  }
  note += partition_note(ratios.reference_partitions, "The CPP reference");
  return note;
}

// Paper values ---------------------------------------------------------------------------------

bool same_number(const std::string& cell, double value) {
  const auto n = paper_number(cell);
  return n && (*n == value || std::fabs(*n - value) < 1e-9);
}

// The first row of `table` whose cells in `columns` satisfy `match`.
const std::vector<std::string>* paper_row(const CsvTable* table,
                                          const std::function<bool(const std::vector<std::string>&)>& match) {
  if (table == nullptr) return nullptr;
  for (const auto& row : table->rows)
    if (match(row)) return &row;
  return nullptr;
}

std::string paper_cell(const CsvTable* table, const std::vector<std::string>* row, const std::string& column) {
  if (table == nullptr || row == nullptr) return "-";
  const auto& cell = (*row)[table->column(column)];
  return cell.empty() ? "(garbled)" : cell;
}

// ours - paper at the printed precision, or "" when either is missing.
std::string delta(const std::string& ours, const std::string& paper, int decimals) {
  const auto a = paper_number(ours), b = paper_number(paper);
  if (!a || !b || std::isinf(*a) || std::isinf(*b)) return "";
  const std::string text = fixed(*a - *b, decimals);
  return (text[0] == '-' || text.find_first_not_of("0.") == std::string::npos) ? text : "+" + text;
}

// How far ours may lie from the paper's before the report marks the cell (PaperDelta, vigil
// report). Ratios: the spread of the row as the paper prints it for Tables 5 and 6 (§5: "values
// allow presentation of overall results as average values and sample standard deviations σ_GR,
// σ_LR"); guards and lengths: our sample SD over the runs; coverages: our σ between solutions.
// Where a row has no spread (one CPP run, an unprinted σ) these stated thresholds stand in.
constexpr double kRatioThreshold = 0.05;          // GR, LR without any σ
constexpr double kValueRelativeThreshold = 0.05;  // guards, lengths of a single run: 5 % of the paper's value
constexpr double kCoverageThreshold = 0.1;        // %coverage: at least 0.1 percentage points

// Records one PaperDelta when both cells are numbers (not "inf", not garbled).
void add_delta(Table& t, std::size_t ours_column, std::size_t paper_column, std::optional<double> ours, const std::string& paper_text,
               double tolerance, const std::string& basis) {
  const auto paper = paper_number(paper_text);
  if (!ours || !paper || !std::isfinite(*ours) || !std::isfinite(*paper)) return;
  t.paper_deltas.push_back({t.rows.size(), paper_column, ours_column, *paper, *ours, tolerance, basis});
}

// The tolerance of a guards or length cell: our SD over runs, else 5 % of the paper's value.
std::pair<double, std::string> value_tolerance(const Summary& ours, const std::string& paper_text) {
  if (ours.n >= 2 && ours.sd && *ours.sd > 0) return {*ours.sd, "our sample SD over " + std::to_string(ours.n) + " runs"};
  return {kValueRelativeThreshold * std::fabs(paper_number(paper_text).value_or(0)), "5 % of the paper's value (a single run has no SD)"};
}

// GR/LR: the paper's σ of the row, else ours, else the stated threshold. `name` is "σ_GR" or "σ_LR".
std::pair<double, std::string> tolerance_of(const std::optional<double>& paper_sd, const std::optional<double>& our_sd, const std::string& name) {
  if (paper_sd) return {*paper_sd, "the paper's " + name + " of this row"};
  if (our_sd) return {*our_sd, "our " + name + " (the paper's is not printed)"};
  return {kRatioThreshold, "stated threshold (no σ on either side)"};
}

// %coverage: our σ between solutions (printed, two decimals), at least kCoverageThreshold.
std::pair<double, std::string> coverage_tolerance(const std::optional<double>& our_sd) {
  if (our_sd && *our_sd > kCoverageThreshold) return {*our_sd, "our σ between solutions"};
  return {kCoverageThreshold, "0.1 percentage points (our σ between solutions is smaller)"};
}

}  // namespace

std::string paper_delta_rule() {
  return "A value of ours is marked when |ours - paper| exceeds the row's spread: for GR and LR the paper's σ of that row "
         "(our σ where the paper prints none, else " + fixed(kRatioThreshold, 2) + "); for guards and tour lengths our sample SD "
         "over the runs (5 % of the paper's value for a single run, e.g. CPP); for %coverage our σ between solutions, at least " +
         fixed(kCoverageThreshold, 1) + " percentage points. Each marked cell names its threshold on hover.";
}

InstanceKey instance_of(const JobRecord& r) { return {r.map_label, r.range, r.disk_vertices}; }

bool range_before(double a, double b) { return a > b; }

std::vector<std::string> algorithm_order(const std::vector<JobRecord>& records) {
  std::set<std::string> present;
  for (const auto& r : records) present.insert(r.algorithm);
  std::vector<std::string> order;
  for (const auto& label : paper_labels())
    if (present.erase(label)) order.push_back(label);
  order.insert(order.end(), present.begin(), present.end());
  return order;
}

Ratios compute_ratios(const std::vector<JobRecord>& records) {
  Ratios ratios;
  std::map<InstanceKey, int> reference_count;
  for (const auto& r : records) {
    if (!r.ok || !is_cpp_reference(r) || r.guards == 0) continue;  // 0 guards cannot divide
    ++reference_count[instance_of(r)];
    auto& best = ratios.references[instance_of(r)];
    // Records are sorted by job id, so ties in the seed resolve the same way every time.
    if (best == nullptr || r.seed < best->seed) best = &r;
  }
  for (const auto& [key, count] : reference_count) ratios.several_reference_seeds |= count > 1;
  std::set<std::string> labels, partitions;
  for (const auto& [key, ref] : ratios.references) labels.insert(ref->algorithm), partitions.insert(cpp_partition(*ref));
  ratios.reference_labels.assign(labels.begin(), labels.end());
  ratios.reference_partitions.assign(partitions.begin(), partitions.end());
  for (const auto& r : records) {
    if (!r.ok) continue;
    const auto it = ratios.references.find(instance_of(r));
    if (it == ratios.references.end()) {
      ratios.without_reference.push_back(&r);
      continue;
    }
    const JobRecord& ref = *it->second;
    RatioSample sample{&r, static_cast<double>(r.guards) / ref.guards, std::nullopt};
    if (&r == &ref) sample.gr = 1.0;  // exactly, whatever the division would round to
    if (r.tour_length() && ref.tour_length() && *ref.tour_length() > 0) sample.lr = *r.tour_length() / *ref.tour_length();
    if (&r == &ref && sample.lr) sample.lr = 1.0;
    ratios.samples.push_back(sample);
  }
  return ratios;
}

std::vector<RatioRow> ratios_by_range(const std::vector<JobRecord>& records, const Ratios& ratios) {
  const auto order = algorithm_order(records);
  std::map<std::tuple<double, std::size_t>, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (const auto& s : ratios.samples) {
    auto& g = groups[{-s.record->range, algorithm_rank(order, s.record->algorithm)}];
    g.first.push_back(s.gr);
    if (s.lr) g.second.push_back(*s.lr);
  }
  std::vector<RatioRow> rows;
  for (const auto& [key, values] : groups)
    rows.push_back({-std::get<0>(key), order[std::get<1>(key)], summarize(values.first), summarize(values.second)});
  return rows;
}

namespace {

// Table 2 -------------------------------------------------------------------------------------
Table map_properties_table(const std::vector<JobRecord>& records) {
  Table t{"table2_map_properties", "Table 2: map properties", {}, {}, {}, {}};
  std::map<std::string, const JobRecord*> first;
  std::set<std::string> keys;
  for (const auto& r : records) {
    if (!r.map_properties.is_object()) continue;
    auto [it, inserted] = first.emplace(r.map_label, &r);
    if (!inserted && it->second->map_properties != r.map_properties)
      t.notes.push_back("map " + r.map_label + ": " + r.job + " reports other properties than " + it->second->job + "; the first is shown");
    for (const auto& [key, value] : r.map_properties.items()) keys.insert(key);
  }
  const std::vector<std::pair<std::string, std::string>> known = {
      {"width", "width [m]"}, {"height", "height [m]"}, {"holes", "holes"}, {"vertices", "vertices"},
      {"workspace_vertices", "reduced vertices (W)"}, {"workspace_holes", "holes (W)"}, {"workspace_parts", "parts (W)"},
      {"free_area", "free area [m²]"}, {"workspace_area", "area of W [m²]"}};
  std::vector<std::string> ordered;
  t.columns = {"map", "spec"};
  for (const auto& [key, heading] : known)
    if (keys.erase(key)) ordered.push_back(key), t.columns.push_back(heading);
  for (const auto& key : keys) ordered.push_back(key), t.columns.push_back(key);
  for (const auto& [label, r] : first) {
    std::vector<std::string> row = {label, r->map};
    for (const auto& key : ordered) row.push_back(r->map_properties.contains(key) ? json_cell(r->map_properties[key]) : "");
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back("As the sweep loaded each map; the (W) columns are the workspace after the polygon filter, the paper's \"reduced vertices\" (Table 2).");
  return t;
}

// Table 3 -------------------------------------------------------------------------------------
// One row of Table 3 as values; the Markdown table and the comparison both format from it.
struct RdsSamplesRow {
  std::string algorithm;
  int m = 0;
  Summary gr, lr;
};
struct RdsSamples {
  std::vector<RdsSamplesRow> rows;
  int unreferenced = 0;  // RDS records without an m = 1 run on their map and range
};

std::optional<RdsSamples> rds_samples_rows(const std::vector<JobRecord>& records, std::vector<std::string>& skipped) {
  // Reference: the mean of the m = 1 runs on the same instance (ALGORITHMS.md §5, "reference
  // for m = 1"); RDS is random, so pairing single runs would compare noise with noise.
  std::map<InstanceKey, std::pair<std::vector<double>, std::vector<double>>> reference;
  std::map<std::string, int> samples_of;
  for (const auto& r : records) {
    const auto m = rds_samples(r);
    if (!m || !r.ok) continue;
    samples_of[r.algorithm] = *m;
    if (*m != 1) continue;
    auto& ref = reference[instance_of(r)];
    ref.first.push_back(r.guards);
    if (r.tour_length()) ref.second.push_back(*r.tour_length());
  }
  if (samples_of.empty()) {
    skipped.push_back("table3_rds_samples: no successful plain RDS records");
    return std::nullopt;
  }
  if (reference.empty()) {
    skipped.push_back("table3_rds_samples: no RDS run with samples m = 1 (the reference)");
    return std::nullopt;
  }
  RdsSamples out;
  std::map<std::pair<int, std::string>, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (const auto& r : records) {
    const auto m = rds_samples(r);
    if (!m || !r.ok) continue;
    const auto it = reference.find(instance_of(r));
    if (it == reference.end()) {
      ++out.unreferenced;
      continue;
    }
    auto& g = groups[{*m, r.algorithm}];
    g.first.push_back(r.guards / summarize(it->second.first).mean);
    const double ref_length = summarize(it->second.second).mean;
    if (r.tour_length() && !it->second.second.empty() && ref_length > 0) g.second.push_back(*r.tour_length() / ref_length);
  }
  for (const auto& [key, values] : groups) out.rows.push_back({key.second, key.first, summarize(values.first), summarize(values.second)});
  return out;
}

Table rds_samples_table(const RdsSamples& samples) {
  Table t{"table3_rds_samples", "Table 3: RDS guards and length ratio against m = 1", {"algorithm", "m", "n", "GR", "σ_GR", "LR", "σ_LR"}, {}, {}, {}};
  for (const auto& row : samples.rows)
    t.rows.push_back({row.algorithm, std::to_string(row.m), std::to_string(row.gr.n), fixed(row.gr.mean, kRatioDecimals),
                      fixed(row.gr.sd, kRatioDecimals), row.lr.n ? fixed(row.lr.mean, kRatioDecimals) : "n/a", fixed(row.lr.sd, kRatioDecimals)});
  t.notes.push_back("Plain RDS records (reduce off) by their samples parameter m. Per-instance ratio = value / mean of the m = 1 runs on the same map and range; mean and sample SD over instances.");
  if (samples.unreferenced > 0)
    t.notes.push_back(std::to_string(samples.unreferenced) + " RDS record(s) left out: no m = 1 run on their map and range.");
  return t;
}

// Tables 5 and 6 ------------------------------------------------------------------------------
Table ratios_by_range_table(const std::vector<RatioRow>& rows, const Ratios& ratios) {
  Table t{"table5_ratios_by_range", "Table 5: GR and LR per visibility range", {"d [m]", "algorithm", "n", "GR", "σ_GR", "LR", "σ_LR"}, {}, {}, {}};
  bool partial_lr = false;
  for (const auto& row : rows) {
    partial_lr |= row.lr.n != row.gr.n;
    t.rows.push_back({range_text(row.range), row.algorithm, std::to_string(row.gr.n), fixed(row.gr.mean, kRatioDecimals),
                      fixed(row.gr.sd, kRatioDecimals), row.lr.n ? fixed(row.lr.mean, kRatioDecimals) : "n/a",
                      fixed(row.lr.sd, kRatioDecimals)});
  }
  t.notes.push_back(reference_note(ratios));
  if (partial_lr) t.notes.push_back("Some LR cells average fewer instances than n: records without a tour, or a CPP tour of length 0.");
  if (!ratios.without_reference.empty())
    t.notes.push_back(std::to_string(ratios.without_reference.size()) + " successful record(s) have no CPP reference on their map and range and are not in this table (see missing_references).");
  return t;
}

Table overall_ratios_table(const std::vector<JobRecord>& records, const Ratios& ratios) {
  Table t{"table6_overall", "Table 6: overall GR and LR", {"algorithm", "n", "GR", "σ_GR", "LR", "σ_LR"}, {}, {}, {}};
  const auto order = algorithm_order(records);
  std::map<std::size_t, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (const auto& s : ratios.samples) {
    auto& g = groups[algorithm_rank(order, s.record->algorithm)];
    g.first.push_back(s.gr);
    if (s.lr) g.second.push_back(*s.lr);
  }
  for (const auto& [rank, values] : groups) {
    const auto gr = summarize(values.first), lr = summarize(values.second);
    t.rows.push_back({order[rank], std::to_string(gr.n), fixed(gr.mean, kRatioDecimals), fixed(gr.sd, kRatioDecimals),
                      lr.n ? fixed(lr.mean, kRatioDecimals) : "n/a", fixed(lr.sd, kRatioDecimals)});
  }
  t.notes.push_back(reference_note(ratios) + " Pooled over every map and range.");
  t.notes.push_back("The paper prints Table 6 as GR, LR, σ_LR, σ_GR; here σ follows its mean.");
  return t;
}

// Tables 9-11 ---------------------------------------------------------------------------------
std::vector<Table> per_map_tables(const std::vector<JobRecord>& records) {
  std::vector<Table> out;
  const auto order = algorithm_order(records);
  std::map<std::string, std::vector<const JobRecord*>> by_map;
  for (const auto& r : records)
    if (r.ok) by_map[r.map_label].push_back(&r);
  for (const auto& [label, list] : by_map) {
    std::vector<JobRecord> copy;
    for (const auto* r : list) copy.push_back(*r);
    const auto algorithms = algorithm_order(copy);
    const auto ranges = ranges_of(copy);
    Table t{"table9_11_" + sanitize(label), "Tables 9-11: guards and tour length on " + label + " (means over runs)", {"d [m]"}, {}, {}, {}};
    for (const auto& a : algorithms) t.columns.push_back(a + " guards");
    for (const auto& a : algorithms) t.columns.push_back(a + " length [m]");
    std::map<std::pair<double, std::string>, std::pair<std::vector<double>, std::vector<double>>> cells;
    std::map<std::string, std::set<int>> runs;
    for (const auto* r : list) {
      auto& c = cells[{r->range, r->algorithm}];
      c.first.push_back(r->guards);
      if (r->tour_length()) c.second.push_back(*r->tour_length());
    }
    for (double d : ranges) {
      std::vector<std::string> row = {range_text(d)}, lengths;
      for (const auto& a : algorithms) {
        const auto it = cells.find({d, a});
        if (it == cells.end()) {
          row.push_back(""), lengths.push_back("");
          continue;
        }
        runs[a].insert(static_cast<int>(it->second.first.size()));
        row.push_back(fixed(summarize(it->second.first).mean, kValueDecimals));
        lengths.push_back(it->second.second.empty() ? "n/a" : fixed(summarize(it->second.second).mean, kValueDecimals));
      }
      row.insert(row.end(), lengths.begin(), lengths.end());
      t.rows.push_back(std::move(row));
    }
    std::string note = "Successful runs per cell:";
    for (const auto& a : algorithms) note += " " + a + " " + count_range(runs[a]) + (a == algorithms.back() ? "." : ",");
    t.notes.push_back(note);
    out.push_back(std::move(t));
  }
  return out;
}

// Table 7 -------------------------------------------------------------------------------------
// One cell group of Table 7 as values: one σ pair, draw mode, outside-W policy, algorithm and d.
struct PositionRow {
  double sigma_a = 0, sigma_r = 0;  // metres
  std::string mode, outside, algorithm;
  double range = 0;
  std::optional<double> planned_range;  // robust placement: the mean shrunk range d' (issue 12 §4)
  Summary coverage;          // over solutions, of each solution's mean %coverage over its repetitions
  double within_sd = 0;      // mean over solutions of the SD within a solution
  std::set<int> repetitions;
  long moved = 0, dropped = 0;
  std::optional<double> gr, lr;  // means over the unperturbed solutions, when they have a CPP reference
};

std::vector<PositionRow> position_rows(const std::vector<JobRecord>& records, const Ratios& ratios) {
  const auto order = algorithm_order(records);
  std::map<const JobRecord*, const RatioSample*> sample_of;
  for (const auto& s : ratios.samples) sample_of[s.record] = &s;
  struct Cell {
    std::vector<double> coverage, within_sd, gr, lr, planned;
    std::set<int> repetitions;
    long moved = 0, dropped = 0;
  };
  // Different draw modes or outside-W policies are different experiments: never pooled.
  std::map<std::tuple<double, double, std::string, std::string, std::size_t, double>, Cell> cells;
  for (const auto& r : records) {
    if (!r.ok) continue;
    for (const auto& p : r.position) {
      auto& c = cells[{p.sigma_a, p.sigma_r, p.mode, p.outside, algorithm_rank(order, r.algorithm), -r.range}];
      c.coverage.push_back(p.coverage_pct_mean);
      c.within_sd.push_back(p.coverage_pct_sd);
      c.repetitions.insert(p.repetitions);
      c.moved += p.moved_into_w;
      c.dropped += p.dropped;
      if (const auto d = r.planned_range()) c.planned.push_back(*d);
      if (const auto it = sample_of.find(&r); it != sample_of.end()) {
        c.gr.push_back(it->second->gr);
        if (it->second->lr) c.lr.push_back(*it->second->lr);
      }
    }
  }
  std::vector<PositionRow> rows;
  for (const auto& [key, c] : cells) {
    PositionRow row{std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), order[std::get<4>(key)],
                    -std::get<5>(key), std::nullopt, summarize(c.coverage), summarize(c.within_sd).mean, c.repetitions, c.moved, c.dropped,
                    std::nullopt, std::nullopt};
    if (!c.planned.empty()) row.planned_range = summarize(c.planned).mean;
    if (!c.gr.empty()) row.gr = summarize(c.gr).mean;
    if (!c.lr.empty()) row.lr = summarize(c.lr).mean;
    rows.push_back(std::move(row));
  }
  return rows;
}

std::optional<Table> position_table(const std::vector<PositionRow>& rows, std::vector<std::string>& skipped) {
  if (rows.empty()) {
    skipped.push_back("table7_position_disturbance: no record has disturbance.position results");
    return std::nullopt;
  }
  Table t{"table7_position_disturbance", "Table 7: coverage under position disturbance",
          {"σ_a [cm]", "σ_r [cm]", "mode", "outside W", "algorithm", "d [m]", "planned d' [m]", "solutions", "repetitions", "coverage [%]", "σ between solutions", "mean σ within solution", "moved into W", "dropped", "GR", "LR"}, {}, {}, {}};
  bool robust = false;
  for (const auto& row : rows) {
    robust |= row.planned_range.has_value();
    t.rows.push_back({fixed(row.sigma_a * 100, 1), fixed(row.sigma_r * 100, 1), row.mode, row.outside, row.algorithm,
                      range_text(row.range), row.planned_range ? fixed(*row.planned_range, 3) : "-", std::to_string(row.coverage.n), count_range(row.repetitions),
                      fixed(row.coverage.mean, kCoverageDecimals), fixed(row.coverage.sd, kCoverageDecimals),
                      fixed(row.within_sd, kCoverageDecimals), std::to_string(row.moved), std::to_string(row.dropped),
                      row.gr ? fixed(*row.gr, kRatioDecimals) : "n/a", row.lr ? fixed(*row.lr, kRatioDecimals) : "n/a"});
  }
  if (robust)
    t.notes.push_back("planned d' = the shrunk range a robust plan (robust_sigma > 0) was made and verified at; its coverage is measured at the nominal d like every other row's.");
  t.notes.push_back("coverage = mean over solutions of each solution's mean %coverage over its repetitions (ALGORITHMS.md §8.1).");
  t.notes.push_back("moved into W / dropped: perturbed guards that fell outside W and were moved to the nearest free point (outside W = nearest) or see nothing (sees_nothing), summed over solutions and repetitions.");
  t.notes.push_back("GR and LR are those of the unperturbed solutions (the paper's Table 7 LR column is not reproduced, ALGORITHMS.md §8.1).");
  return t;
}

// Table 8 -------------------------------------------------------------------------------------
struct RangeReductionRow {
  std::string algorithm;
  double range = 0, fraction = 0, reduced_range = 0;
  Summary coverage;  // over solutions
};

std::vector<RangeReductionRow> range_reduction_rows(const std::vector<JobRecord>& records) {
  const auto order = algorithm_order(records);
  std::map<std::tuple<std::size_t, double, double>, std::pair<std::vector<double>, double>> cells;
  for (const auto& r : records) {
    if (!r.ok) continue;
    for (const auto& x : r.range_reduction) {
      auto& c = cells[{algorithm_rank(order, r.algorithm), -r.range, -x.fraction}];
      c.first.push_back(x.coverage_pct);
      c.second = x.range > 0 ? x.range : x.fraction * r.range;
    }
  }
  std::vector<RangeReductionRow> rows;
  for (const auto& [key, c] : cells)
    rows.push_back({order[std::get<0>(key)], -std::get<1>(key), -std::get<2>(key), c.second, summarize(c.first)});
  return rows;
}

std::optional<Table> range_reduction_table(const std::vector<RangeReductionRow>& rows, std::vector<std::string>& skipped) {
  if (rows.empty()) {
    skipped.push_back("table8_range_disturbance: no record has disturbance.range results");
    return std::nullopt;
  }
  Table t{"table8_range_disturbance", "Table 8: coverage with the visibility range reduced to f·d",
          {"algorithm", "d [m]", "reduced", "d' [m]", "solutions", "coverage [%]", "σ"}, {}, {}, {}};
  for (const auto& row : rows)
    t.rows.push_back({row.algorithm, range_text(row.range), percent_label(row.fraction), range_text(row.reduced_range),
                      std::to_string(row.coverage.n), fixed(row.coverage.mean, kCoverageDecimals), fixed(row.coverage.sd, kCoverageDecimals)});
  t.notes.push_back("dX% = range reduced to X % of d with the guards unchanged (ALGORITHMS.md §8.2); mean and sample SD over solutions.");
  return t;
}

// Fig. 10 data (wall clock) -------------------------------------------------------------------
std::optional<double> seconds(const nlohmann::json& timing, const char* key) {
  if (!timing.is_object() || !timing.contains(key)) return std::nullopt;
  const auto& v = timing[key];
  if (v.is_number()) return v.get<double>();
  if (v.is_object() && v.contains("total") && v["total"].is_number()) return v["total"].get<double>();
  return std::nullopt;
}

Table timing_table(const std::vector<JobRecord>& records) {
  Table t{"fig10_time_vs_guards", "Fig. 10 data: computing time against the number of guards",
          {"job", "algorithm", "map", "d [m]", "seed", "guards", "plan [s]", "tour [s]", "total [s]"}, {}, {}, {}};
  for (const auto& r : records) {
    if (!r.ok) continue;
    auto cell = [&](const char* key) {
      const auto s = seconds(r.timing, key);
      if (!s) return std::string();
      char buffer[32];  // significant digits: placement takes from microseconds to hours
      std::snprintf(buffer, sizeof buffer, "%.6g", *s);
      return std::string(buffer);
    };
    t.rows.push_back({r.job, r.algorithm, r.map_label, range_text(r.range), std::to_string(r.seed), std::to_string(r.guards),
                      cell("plan"), cell("tour"), cell("total")});
  }
  t.notes.push_back("Wall-clock seconds: the only content that differs between identical runs. plan = guard placement (with reduction and verification), tour = distance matrix and TSP.");
  return t;
}

// Failures and missing references -------------------------------------------------------------
Table failures_table(const std::vector<JobRecord>& records) {
  // No line numbers here: they depend on which worker finished first.
  Table t{"failures", "Failed jobs", {"job", "map", "d [m]", "algorithm", "seed", "error", "stage", "kind"}, {}, {}, {}};
  for (const auto& r : records)
    if (!r.ok)
      t.rows.push_back({r.job, r.map_label, range_text(r.range), r.algorithm, std::to_string(r.seed), r.error, r.error_stage, r.error_kind});
  t.notes.push_back(std::to_string(t.rows.size()) + " of " + std::to_string(records.size()) +
                    " records failed; failed records are in no other table (never averaged).");
  return t;
}

Table missing_references_table(const Ratios& ratios) {
  Table t{"missing_references", "Instances without a CPP reference (no GR/LR)", {"map", "d [m]", "disk vertices", "records", "algorithms"}, {}, {}, {}};
  std::map<InstanceKey, std::pair<int, std::set<std::string>>> groups;
  for (const auto* r : ratios.without_reference) {
    auto& g = groups[instance_of(*r)];
    ++g.first;
    g.second.insert(r->algorithm);
  }
  for (const auto& [key, g] : groups) {
    std::string algorithms;
    for (const auto& a : g.second) algorithms += (algorithms.empty() ? "" : ", ") + a;
    t.rows.push_back({key.map_label, range_text(key.range), std::to_string(key.disk_vertices), std::to_string(g.first), algorithms});
  }
  t.notes.push_back("GR and LR need a successful CPP run (planner cpp, reduce off) on the same map and range; these records are left out of Tables 5-7 instead of being divided by nothing.");
  return t;
}

// Comparison sheet ----------------------------------------------------------------------------
struct Means {
  Summary guards, length;
};
std::map<std::tuple<std::string, double, std::string>, Means> value_means(const std::vector<JobRecord>& records) {
  std::map<std::tuple<std::string, double, std::string>, std::pair<std::vector<double>, std::vector<double>>> groups;
  for (const auto& r : records) {
    if (!r.ok) continue;
    auto& g = groups[{r.map_label, r.range, r.algorithm}];
    g.first.push_back(r.guards);
    if (r.tour_length()) g.second.push_back(*r.tour_length());
  }
  std::map<std::tuple<std::string, double, std::string>, Means> out;
  for (const auto& [key, g] : groups) out[key] = {summarize(g.first), summarize(g.second)};
  return out;
}

bool is_paper_label(const std::string& label) {
  return std::find(paper_labels().begin(), paper_labels().end(), label) != paper_labels().end();
}

// Appendix B (Figs. 11-14) and Tables 9-11: absolute guards and lengths on the paper's maps.
Table compare_values(const std::string& id, const std::string& title, const CsvTable* paper_table,
                     const std::vector<std::tuple<std::string, double, std::string, const std::vector<std::string>*>>& keys,
                     const std::map<std::tuple<std::string, double, std::string>, Means>& means, const std::string& guards_column,
                     const std::string& length_column) {
  const bool with_paper = paper_table != nullptr;
  Table t{id, title, {"map", "d [m]", "algorithm", "runs"}, {}, {}, {}};
  if (with_paper) t.columns.insert(t.columns.end(), {"guards (paper)", "guards (ours)", "Δ guards", "length [m] (paper)", "length [m] (ours)", "Δ length"});
  else t.columns.insert(t.columns.end(), {"guards (ours)", "length [m] (ours)"});
  for (const auto& [map, d, algorithm, row] : keys) {
    const auto it = means.find({map, d, algorithm});
    if (it == means.end()) continue;
    const std::string guards = fixed(it->second.guards.mean, kValueDecimals);
    const std::string length = it->second.length.n ? fixed(it->second.length.mean, kValueDecimals) : "n/a";
    std::vector<std::string> cells = {map, range_text(d), algorithm, std::to_string(it->second.guards.n)};
    if (with_paper) {
      const std::string pg = row ? (*row)[paper_table->column(guards_column)] : "-";
      const std::string pl = row ? (*row)[paper_table->column(length_column)] : "-";
      const auto [gt, gb] = value_tolerance(it->second.guards, pg);
      add_delta(t, 5, 4, it->second.guards.mean, pg, gt, gb);
      if (it->second.length.n) {
        const auto [lt, lb] = value_tolerance(it->second.length, pl);
        add_delta(t, 8, 7, it->second.length.mean, pl, lt, lb);
      }
      cells.insert(cells.end(), {pg, guards, delta(guards, pg, kValueDecimals), pl, length, delta(length, pl, kValueDecimals)});
    } else {
      cells.insert(cells.end(), {guards, length});
    }
    t.rows.push_back(std::move(cells));
  }
  return t;
}

// Issue 12's targets ---------------------------------------------------------------------------
// Which of issue 12's targets the records meet, per (map, d), with the numbers: greedy (§2) fewer
// mean guards than RDS and BP at <= 3x BP's mean placement time; the tour-aware planner (§3) a
// mean tour >= 5 % shorter than BP's; robust placement (§4) >= 99.99 % mean coverage under Table
// 7's first disturbance (sigma_a = 14 cm, sigma_r = 8 cm, per guard, nearest), with its cost in
// guards and length against the same planner and parameters without robust_sigma. Methods are
// recognised by planner and params (greedy, tour, robust_sigma > 0), references by label (RDS, BP).
constexpr double kGreedyTimeFactor = 3.0, kTourShorter = 0.05, kRobustCoverage = 99.99;

double robust_sigma_of(const JobRecord& r) {
  const auto it = r.params.find("robust_sigma");
  return it != r.params.end() && it->is_number() ? it->get<double>() : 0.0;
}
// Every robust placement parameter (planners/registry.cpp): the shrink's and robust_views' (issue 12
// §4), so that a robust_views variant too costs against the plain plan.
nlohmann::json without_robust(nlohmann::json params) {
  for (const char* key : {"robust_sigma", "robust_k", "robust_views", "robust_k_views", "robust_views_range", "robust_views_prune"})
    params.erase(key);
  return params;
}
bool table7_first_setting(const PositionDisturbance& p) {
  return std::fabs(p.sigma_a - 0.14) < 1e-9 && std::fabs(p.sigma_r - 0.08) < 1e-9 && p.mode == "per_guard" && p.outside == "nearest";
}

std::optional<Table> issue12_targets(const std::vector<JobRecord>& records) {
  struct Group {
    std::vector<double> guards, length, time, coverage;
    std::string planner;
    nlohmann::json params;
    bool robust = false;
  };
  std::map<std::tuple<std::string, double, std::string>, Group> groups;  // (map, d, label)
  std::set<std::string> greedy, tour, robust;
  for (const auto& r : records) {
    if (!r.ok) continue;
    auto& g = groups[{r.map_label, r.range, r.algorithm}];
    g.planner = r.planner;
    g.params = r.params;
    g.robust = robust_sigma_of(r) > 0;
    g.guards.push_back(r.guards);
    if (r.tour_length()) g.length.push_back(*r.tour_length());
    if (const auto t = seconds(r.timing, "plan")) g.time.push_back(*t);
    for (const auto& p : r.position)
      if (table7_first_setting(p)) g.coverage.push_back(p.coverage_pct_mean);
    if (g.robust) robust.insert(r.algorithm);
    else if (r.planner == "greedy") greedy.insert(r.algorithm);
    else if (r.planner == "tour") tour.insert(r.algorithm);
  }
  if (greedy.empty() && tour.empty() && robust.empty()) return std::nullopt;
  Table t{"comparison_issue12", "Issue 12's targets: met or not, per map and range", {"target", "method", "map", "d [m]", "runs", "ours", "against", "criterion", "met"}, {}, {}, {}};
  std::map<std::string, std::pair<int, int>> tally;  // target -> (met, cells)
  const auto mean = [](const std::vector<double>& v) { return summarize(v).mean; };
  const auto find = [&](const std::string& map, double d, const std::string& label) -> const Group* {
    const auto it = groups.find({map, d, label});
    return it == groups.end() ? nullptr : &it->second;
  };
  const auto add = [&](const std::string& target, const std::string& method, const std::string& map, double d, std::size_t runs,
                       const std::string& ours, const std::string& against, const std::string& criterion, std::optional<bool> met) {
    auto& [yes, cells] = tally[target];
    ++cells;
    if (met && *met) ++yes;
    t.rows.push_back({target, method, map, range_text(d), std::to_string(runs), ours, against, criterion, met ? (*met ? "met" : "not met") : "n/a"});
  };
  for (const auto& [key, g] : groups) {
    const auto& [map, d, label] = key;
    const Group* bp = find(map, d, "BP");
    if (greedy.count(label)) {
      const Group* rds = find(map, d, "RDS");
      if (!bp || !rds) continue;
      const double guards = mean(g.guards);
      const bool fewer = guards < mean(rds->guards) && guards < mean(bp->guards);
      std::optional<double> factor;
      if (!g.time.empty() && !bp->time.empty() && mean(bp->time) > 0) factor = mean(g.time) / mean(bp->time);
      add("§2 greedy", label, map, d, g.guards.size(),
          fixed(guards, kValueDecimals) + " guards, " + (factor ? fixed(*factor, 1) + "× BP's time" : "time n/a"),
          "RDS " + fixed(mean(rds->guards), kValueDecimals) + ", BP " + fixed(mean(bp->guards), kValueDecimals) + " guards",
          "fewer guards than RDS and BP at ≤ 3× BP's placement time", factor ? std::optional<bool>(fewer && *factor <= kGreedyTimeFactor) : std::nullopt);
    } else if (tour.count(label)) {
      if (!bp || g.length.empty() || bp->length.empty()) continue;
      const double change = mean(g.length) / mean(bp->length) - 1;
      add("§3 tour-aware", label, map, d, g.length.size(), fixed(mean(g.length), kValueDecimals) + " m (" + (change > 0 ? "+" : "") + fixed(100 * change, 1) + " %)",
          "BP " + fixed(mean(bp->length), kValueDecimals) + " m", "mean tour ≥ 5 % shorter than BP's", change <= -kTourShorter);
    } else if (robust.count(label)) {
      // The same planner and parameters without robust_sigma: the unshrunk plan it costs against.
      const Group* base = nullptr;
      std::string base_label;
      for (const auto& [other, h] : groups)
        if (std::get<0>(other) == map && std::get<1>(other) == d && !h.robust && h.planner == g.planner &&
            without_robust(h.params) == without_robust(g.params))
          base = &h, base_label = std::get<2>(other);
      std::string against = "no unshrunk plan of the same planner and parameters";
      if (base) {
        against = base_label + " " + fixed(mean(base->guards), kValueDecimals) + " guards";
        if (!base->coverage.empty()) against += ", " + fixed(mean(base->coverage), 3) + " %";
        against += "; cost " + fixed(100 * (mean(g.guards) / mean(base->guards) - 1), 1) + " % guards";
        if (!g.length.empty() && !base->length.empty())
          against += ", " + fixed(100 * (mean(g.length) / mean(base->length) - 1), 1) + " % length";
      }
      if (g.coverage.empty()) {
        add("§4 robust", label, map, d, g.guards.size(), "no Table 7 disturbance (σ = 14, 8 cm) recorded", against, "≥ 99.99 % under σ = (14, 8) cm", std::nullopt);
        continue;
      }
      const double coverage = mean(g.coverage);
      add("§4 robust", label, map, d, g.coverage.size(), fixed(coverage, 3) + " %" + (std::isinf(d) ? " (d = inf: nothing to shrink)" : ""), against,
          "≥ 99.99 % under σ = (14, 8) cm", coverage >= kRobustCoverage);
    }
  }
  // By target (§2, §3, §4), then map and range as above.
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; });
  for (const auto& [target, counts] : tally)
    t.notes.push_back(target + ": met on " + std::to_string(counts.first) + " of " + std::to_string(counts.second) + " (map, d) cells.");
  t.notes.push_back("Means over the runs of each (map, d, method). Placement time: the records' timing_s.plan (wall clock, so this section alone depends on the machine's load). Coverage: the mean over solutions of Table 7's mean over 20 repetitions, printed to 3 decimals; a robust plan is verified exactly at its shrunk d' and disturbed at the nominal d.");
  return t;
}

// Built from the typed rows of Tables 3, 5, 7 and 8 (never from their formatted cells), so that
// the layout of those tables can change without touching this sheet (issue 10 §2).
std::vector<Table> comparison_tables(const std::vector<JobRecord>& records, const Ratios& ratios, const std::vector<RatioRow>& by_range,
                                     const std::optional<RdsSamples>& table3, const std::vector<PositionRow>& position,
                                     const std::vector<RangeReductionRow>& range_reduction, const PaperTables* paper) {
  std::vector<Table> out;
  const auto means = value_means(records);
  auto find = [&](const char* stem) { return paper ? paper->find(stem) : nullptr; };

  // Appendix B: dense (d = 4) and potholes (d = 2), CPP / RDS / BP.
  {
    const CsvTable* csv = find("appendixB_examples");
    std::vector<std::tuple<std::string, double, std::string, const std::vector<std::string>*>> keys;
    if (csv) {
      for (const auto& row : csv->rows) {
        const auto d = paper_number(row[csv->column("d")]);
        if (d) keys.emplace_back(row[csv->column("map")], *d, row[csv->column("method")], &row);
      }
    } else {
      for (const auto& [key, m] : means)
        if ((std::get<0>(key) == "dense" || std::get<0>(key) == "potholes") && is_paper_label(std::get<2>(key)))
          keys.emplace_back(std::get<0>(key), std::get<1>(key), std::get<2>(key), nullptr);
    }
    auto t = compare_values("comparison_appendixB", "Appendix B (Figs. 11-14): guards and tour length", csv, keys, means, "guards", "length_m");
    if (t.rows.empty()) t.notes.push_back("No successful record on a map labelled dense or potholes with algorithm CPP, RDS or BP at the paper's d (dense 4 m, potholes 2 m).");
    t.notes.push_back("Maps matched by label (dense, potholes, ...), algorithms by label (CPP, RDS, BP), at the paper's d. The paper's BP uses b = 0.5 m on dense and 1 m on potholes; compare the BP row only if the config sets the same b.");
    std::set<std::string> partitions;
    for (const auto& r : records)
      if (r.ok && r.algorithm == "CPP" && r.planner == "cpp" && (r.map_label == "dense" || r.map_label == "potholes"))
        partitions.insert(cpp_partition(r));
    if (!partitions.empty())
      t.notes.push_back("CPP row:" + partition_note({partitions.begin(), partitions.end()}, "CPP") +
                        " The paper's CPP partition is Seidel's trapezoidal decomposition (§4.1), i.e. partition=trapezoids.");
    t.notes.push_back("Figs. 13 and 14 print identical guard counts for two maps (NOTES.md: a likely copy-paste error); do not read their guard columns as targets.");
    out.push_back(std::move(t));
  }

  // Table 3.
  if (table3) {
    const CsvTable* csv = find("table3_rds_samples");
    Table t{"comparison_table3", "Table 3: RDS samples, ratios against m = 1", {"algorithm", "m"}, {}, {}, {}};
    if (csv) t.columns.insert(t.columns.end(), {"GR (paper)", "GR (ours)", "LR (paper)", "LR (ours)"});
    else t.columns.insert(t.columns.end(), {"GR (ours)", "LR (ours)"});
    for (const auto& row : table3->rows) {
      const std::string m = std::to_string(row.m), gr = fixed(row.gr.mean, kRatioDecimals);
      const std::string lr = row.lr.n ? fixed(row.lr.mean, kRatioDecimals) : "n/a";
      const auto* p = paper_row(csv, [&](const auto& r) { return same_number(r[csv->column("m")], row.m); });
      if (csv) {
        // Table 3 of the paper prints no σ: ours (σ_GR, σ_LR of the m-runs) is the row's spread,
        // as printed (two decimals), like the value itself (PaperDelta).
        const auto pg = paper_cell(csv, p, "guards_ratio"), pl = paper_cell(csv, p, "length_ratio");
        const auto sg = paper_number(fixed(row.gr.sd, kRatioDecimals)), sl = paper_number(fixed(row.lr.sd, kRatioDecimals));
        add_delta(t, 3, 2, paper_number(gr), pg, sg.value_or(kRatioThreshold), sg ? "our σ_GR (the paper prints none)" : "stated threshold");
        add_delta(t, 5, 4, paper_number(lr), pl, sl.value_or(kRatioThreshold), sl ? "our σ_LR (the paper prints none)" : "stated threshold");
        t.rows.push_back({row.algorithm, m, pg, gr, pl, lr});
      }
      else t.rows.push_back({row.algorithm, m, gr, lr});
    }
    t.notes.push_back("The paper's m = 5, m = 10 and the GR at m = 100 are garbled in print (NOTES.md, Table 3).");
    out.push_back(std::move(t));
  }

  // Table 5: RDS and BP per range.
  {
    const CsvTable* csv = find("table5_rds_bp_by_range");
    Table t{"comparison_table5", "Table 5: GR and LR per range (RDS, BP)", {"d [m]", "algorithm", "n"}, {}, {}, {}};
    const std::vector<std::string> stats = {"GR", "σ_GR", "LR", "σ_LR"};
    const std::vector<std::string> suffix = {"gr", "sigma_gr", "lr", "sigma_lr"};
    for (const auto& s : stats) {
      if (csv) t.columns.push_back(s + " (paper)");
      t.columns.push_back(s + " (ours)");
    }
    for (const auto& row : by_range) {
      if (row.algorithm != "RDS" && row.algorithm != "BP") continue;
      const auto* p = paper_row(csv, [&](const auto& r) { return same_number(r[csv->column("d")], row.range); });
      const std::vector<std::string> ours = {fixed(row.gr.mean, kRatioDecimals), fixed(row.gr.sd, kRatioDecimals),
                                             row.lr.n ? fixed(row.lr.mean, kRatioDecimals) : "n/a", fixed(row.lr.sd, kRatioDecimals)};
      std::vector<std::string> cells = {range_text(row.range), row.algorithm, std::to_string(row.gr.n)};
      const std::string prefix = row.algorithm == "RDS" ? "rds_" : "bp_";
      for (std::size_t i = 0; i < stats.size(); ++i) {
        if (csv) cells.push_back(paper_cell(csv, p, prefix + suffix[i]));
        cells.push_back(ours[i]);
      }
      if (csv) {  // the means (GR, LR) against the paper's σ of the same row
        const std::vector<const Summary*> summary = {&row.gr, &row.lr};
        for (std::size_t k = 0; k < 2; ++k) {
          const std::size_t mean = 2 * k, sd = 2 * k + 1;  // index into stats
          const auto psd = paper_number(paper_cell(csv, p, prefix + suffix[sd]));
          const auto [tol, basis] = tolerance_of(psd, summary[k]->sd, stats[sd]);
          if (summary[k]->n) add_delta(t, 3 + 2 * mean + 1, 3 + 2 * mean, summary[k]->mean, cells[3 + 2 * mean], tol, basis);
        }
      }
      t.rows.push_back(std::move(cells));
    }
    t.notes.push_back(reference_note(ratios));
    out.push_back(std::move(t));
  }

  // Table 6.
  {
    const CsvTable* csv = find("table6_overall");
    Table t{"comparison_table6", "Table 6: overall GR and LR", {"algorithm", "n"}, {}, {}, {}};
    const std::vector<std::pair<std::string, std::string>> stats = {{"GR", "gr"}, {"σ_GR", "sigma_gr"}, {"LR", "lr"}, {"σ_LR", "sigma_lr"}};
    for (const auto& s : stats) {
      if (csv) t.columns.push_back(s.first + " (paper)");
      t.columns.push_back(s.first + " (ours)");
    }
    const auto order = algorithm_order(records);
    std::map<std::size_t, std::pair<std::vector<double>, std::vector<double>>> groups;
    for (const auto& s : ratios.samples) {
      if (!is_paper_label(s.record->algorithm)) continue;
      auto& g = groups[algorithm_rank(order, s.record->algorithm)];
      g.first.push_back(s.gr);
      if (s.lr) g.second.push_back(*s.lr);
    }
    for (const auto& [rank, values] : groups) {
      const auto gr = summarize(values.first), lr = summarize(values.second);
      const auto& method = order[rank];  // a local, not the binding: clang before 16 cannot capture bindings
      const auto* p = paper_row(csv, [&](const auto& r) { return r[csv->column("method")] == method; });
      const std::vector<std::string> ours = {fixed(gr.mean, kRatioDecimals), fixed(gr.sd, kRatioDecimals),
                                             lr.n ? fixed(lr.mean, kRatioDecimals) : "n/a", fixed(lr.sd, kRatioDecimals)};
      std::vector<std::string> cells = {order[rank], std::to_string(gr.n)};
      for (std::size_t i = 0; i < stats.size(); ++i) {
        if (csv) cells.push_back(paper_cell(csv, p, stats[i].second));
        cells.push_back(ours[i]);
      }
      if (csv) {
        const std::vector<const Summary*> summary = {&gr, &lr};
        for (std::size_t k = 0; k < 2; ++k) {
          const std::size_t mean = 2 * k, sd = 2 * k + 1;
          const auto psd = paper_number(paper_cell(csv, p, stats[sd].second));
          const auto [tol, basis] = tolerance_of(psd, summary[k]->sd, stats[sd].first);
          if (summary[k]->n) add_delta(t, 2 + 2 * mean + 1, 2 + 2 * mean, summary[k]->mean, cells[2 + 2 * mean], tol, basis);
        }
      }
      t.rows.push_back(std::move(cells));
    }
    t.notes.push_back("The paper pools 3 maps x 8 ranges x 20 runs; ours pools whatever the sweep ran.");
    out.push_back(std::move(t));
  }

  // The %coverage cells of Tables 7 and 8 after a row's key cells: ours alone, or with the paper's
  // table the paper's value, ours and Δ, ours marked against the paper's (columns by position in
  // `cells`, so a key column added before them moves them along).
  const auto append_coverage = [](Table& t, std::vector<std::string>& cells, const CsvTable* csv,
                                  const std::vector<std::string>* paper, const std::string& ours,
                                  const std::optional<double>& our_sd) {
    if (!csv) {
      cells.push_back(ours);
      return;
    }
    const auto pc = paper_cell(csv, paper, "coverage_pct");
    const auto [tol, basis] = coverage_tolerance(paper_number(fixed(our_sd, kCoverageDecimals)));
    add_delta(t, cells.size() + 1, cells.size(), paper_number(ours), pc, tol, basis);
    cells.insert(cells.end(), {pc, ours, delta(ours, pc, kCoverageDecimals)});
  };

  // Table 7 (per-guard and per-solution modes are separate rows).
  if (!position.empty()) {
    const CsvTable* csv = find("table7_position_disturbance");
    Table t{"comparison_table7", "Table 7: %coverage under position disturbance", {"σ_a [cm]", "σ_r [cm]", "mode", "outside W", "algorithm", "d [m]", "solutions"}, {}, {}, {}};
    if (csv) t.columns.insert(t.columns.end(), {"coverage [%] (paper)", "coverage [%] (ours)", "Δ"});
    else t.columns.push_back("coverage [%] (ours)");
    for (const auto& row : position) {
      if (!is_paper_label(row.algorithm)) continue;
      const std::string sa = fixed(row.sigma_a * 100, 1), sr = fixed(row.sigma_r * 100, 1), d = range_text(row.range);
      const std::string coverage = fixed(row.coverage.mean, kCoverageDecimals);
      // The paper prints σ in cm with at most one decimal: match at that precision.
      const double sa_cm = paper_number(sa).value_or(NAN), sr_cm = paper_number(sr).value_or(NAN);
      const auto* p = paper_row(csv, [&](const auto& r) {
        return same_number(r[csv->column("sigma_a_cm")], sa_cm) && same_number(r[csv->column("sigma_r_cm")], sr_cm) &&
               r[csv->column("method")] == row.algorithm && same_number(r[csv->column("d")], row.range);
      });
      std::vector<std::string> cells = {sa, sr, row.mode, row.outside, row.algorithm, d, std::to_string(row.coverage.n)};
      append_coverage(t, cells, csv, p, coverage, row.coverage.sd);
      t.rows.push_back(std::move(cells));
    }
    t.notes.push_back("The paper says neither whether the accuracy error is drawn per guard or per solution nor what happens to a guard pushed outside W (ALGORITHMS.md §8.1); every variant is compared with the same paper column.");
    out.push_back(std::move(t));
  }

  // Table 8.
  if (!range_reduction.empty()) {
    const CsvTable* csv = find("table8_range_disturbance");
    Table t{"comparison_table8", "Table 8: %coverage with a reduced range", {"algorithm", "d [m]", "reduced", "solutions"}, {}, {}, {}};
    if (csv) t.columns.insert(t.columns.end(), {"coverage [%] (paper)", "coverage [%] (ours)", "Δ"});
    else t.columns.push_back("coverage [%] (ours)");
    for (const auto& row : range_reduction) {
      if (!is_paper_label(row.algorithm)) continue;
      const std::string reduced = percent_label(row.fraction), coverage = fixed(row.coverage.mean, kCoverageDecimals);
      const auto* p = paper_row(csv, [&](const auto& r) {
        return r[csv->column("method")] == row.algorithm && same_number(r[csv->column("d")], row.range) && r[csv->column("reduced_d_label")] == reduced;
      });
      std::vector<std::string> cells = {row.algorithm, range_text(row.range), reduced, std::to_string(row.coverage.n)};
      append_coverage(t, cells, csv, p, coverage, row.coverage.sd);
      t.rows.push_back(std::move(cells));
    }
    out.push_back(std::move(t));
  }

  // Tables 9-11, only when the sweep ran maps labelled jh, ta or pb.
  for (const auto& [label, stem] : std::vector<std::pair<std::string, std::string>>{{"jh", "table9_jh"}, {"ta", "table10_ta"}, {"pb", "table11_pb"}}) {
    bool present = false;
    for (const auto& [key, m] : means) present |= std::get<0>(key) == label;
    if (!present) continue;
    const CsvTable* csv = find(stem.c_str());
    std::vector<std::tuple<std::string, double, std::string, const std::vector<std::string>*>> keys;
    for (const auto& [key, m] : means) {
      if (std::get<0>(key) != label || !is_paper_label(std::get<2>(key))) continue;
      const double d = std::get<1>(key);  // a local, not the binding: clang before 16 cannot capture bindings
      const auto* p = paper_row(csv, [&](const auto& r) { return same_number(r[csv->column("d")], d); });
      keys.emplace_back(label, std::get<1>(key), std::get<2>(key), p);
    }
    // Paper columns are per method: cpp_guards, rds_guards, ... ; split the rows by method.
    Table merged{"comparison_" + stem, "Table " + stem.substr(5, stem.find('_') - 5) + ": guards and length on " + label, {}, {}, {}, {}};
    for (const std::string method : {"CPP", "RDS", "BP"}) {
      std::vector<std::tuple<std::string, double, std::string, const std::vector<std::string>*>> subset;
      for (const auto& k : keys)
        if (std::get<2>(k) == method) subset.push_back(k);
      std::string lower = method;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      auto t = compare_values("", "", csv, subset, means, lower + "_guards", lower + "_length_m");
      merged.columns = t.columns;
      for (auto d : t.paper_deltas) {
        d.row += merged.rows.size();
        merged.paper_deltas.push_back(std::move(d));
      }
      merged.rows.insert(merged.rows.end(), t.rows.begin(), t.rows.end());
    }
    if (!merged.rows.empty()) out.push_back(std::move(merged));
  }

  if (auto t = issue12_targets(records)) out.push_back(std::move(*t));
  return out;
}

}  // namespace

TableSet build_tables(const std::vector<JobRecord>& records, const PaperTables* paper, const std::string& paper_note) {
  TableSet set;
  const auto ratios = compute_ratios(records);
  const auto by_range = ratios_by_range(records, ratios);
  set.tables.push_back(map_properties_table(records));
  const auto table3 = rds_samples_rows(records, set.skipped);
  if (table3) set.tables.push_back(rds_samples_table(*table3));
  set.tables.push_back(ratios_by_range_table(by_range, ratios));
  set.tables.push_back(overall_ratios_table(records, ratios));
  const auto position = position_rows(records, ratios);
  if (auto t = position_table(position, set.skipped)) set.tables.push_back(std::move(*t));
  const auto range_reduction = range_reduction_rows(records);
  if (auto t = range_reduction_table(range_reduction, set.skipped)) set.tables.push_back(std::move(*t));
  for (auto& t : per_map_tables(records)) set.tables.push_back(std::move(t));
  set.tables.push_back(failures_table(records));
  set.tables.push_back(missing_references_table(ratios));
  set.timing.push_back(timing_table(records));
  set.comparison = comparison_tables(records, ratios, by_range, table3, position, range_reduction, paper);
  if (paper == nullptr) {
    set.comparison_notes.push_back("Paper columns skipped: " + (paper_note.empty() ? std::string("no paper tables given") : paper_note) + ".");
  } else {
    set.comparison_notes.push_back("Paper values from " + paper->dir.string() + " (as printed; NOTES.md lists the doubtful cells).");
    if (!paper_note.empty()) set.comparison_notes.push_back(paper_note);
  }
  if (!ratios.reference_partitions.empty())
    set.comparison_notes.push_back(
        "GR and LR divide by CPP (planner cpp, reduce off);" + partition_note(ratios.reference_partitions, "that reference") +
        " The paper's is Seidel's trapezoidal decomposition (§4.1: \"The primal convex partition is found by Seidel's algorithm [23]\"), partition=trapezoids.");
  return set;
}

}  // namespace vigil::experiments::tables
