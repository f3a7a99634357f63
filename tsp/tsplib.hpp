// Reading and writing TSPLIB files (Reinelt 1991): symmetric TSP instances with EUC_2D,
// CEIL_2D, ATT, GEO or EXPLICIT weights, and .tour files. Every problem in a file is reported
// as vigil::InputError("FILE", line, "problem").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tsp/distance_matrix.hpp"

namespace vigil::tsp {

struct TsplibInstance {
  std::string name;     // NAME, or the file stem when absent
  std::string comment;  // COMMENT lines joined by "; "
  CostFunction cost;    // n = cost.size()
};

// Reads a symmetric TSP instance (TYPE: TSP). Node ids in the file are 1-based; in the
// returned instance node k-1 is file node k.
TsplibInstance read_tsplib(const std::string& path);
// The same from text in memory (tests, the fuzzer); `source` names it in messages and gives the
// name when the text has no NAME.
TsplibInstance parse_tsplib(std::string_view text, const std::string& source);

// Writes `order` (0-based nodes) as a TSPLIB tour file with 1-based ids, "-1" and "EOF".
void write_tour(const std::string& path, const std::string& name, const std::vector<int>& order,
                const std::string& comment = "");

// Reads a TSPLIB tour file and returns the 0-based order. With expected_n > 0 the tour must
// have exactly that many nodes. Errors (not a permutation, bad ids, ...) are InputErrors.
std::vector<int> read_tour(const std::string& path, int expected_n = 0);

}  // namespace vigil::tsp
