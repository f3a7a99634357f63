#include "tests/fuzz/entry_points.hpp"

#include <stdexcept>

namespace vigil::fuzz {

std::vector<std::string> target_names() { return {"config", "guards", "map", "tsplib"}; }

void run_target(const std::string& target, std::string_view bytes) {
  if (target == "map") return map_input(bytes);
  if (target == "tsplib") return tsplib_input(bytes);
  if (target == "config") return config_input(bytes, default_maps_dir());
  if (target == "guards") return guards_input(bytes);
  throw std::invalid_argument("unknown fuzz target '" + target + "'");
}

}  // namespace vigil::fuzz
