#include "tests/fuzz/entry_points.hpp"

#include "tests/fuzz/expecting_input_errors.hpp"
#include <algorithm>

#include "tsp/tsplib.hpp"

namespace vigil::fuzz {

void tsplib_input(std::string_view bytes) {
  expecting_input_errors([&] {
    const tsp::TsplibInstance instance = tsp::parse_tsplib(bytes, "fuzz.tsp");
    const int n = instance.cost.size();
    // Evaluate the metric on a few edges: the coordinate conversions (GEO, ATT) run here.
    volatile double sink = 0;
    for (int i = 0; i < std::min(n, 8); ++i) sink = sink + instance.cost(i, (i + 1) % n);
  });
}

}  // namespace vigil::fuzz
