#include "tests/fuzz/entry_points.hpp"

#include "tests/fuzz/expecting_input_errors.hpp"
#include <cstdlib>

#include "experiments/sweep/config.hpp"
#include "planners/guard_planner.hpp"

namespace vigil::fuzz {

void config_input(std::string_view bytes, const std::filesystem::path& maps_dir) {
  expecting_input_errors<planners::ParamError>([&] { (void)sweep::parse_config_text(bytes, "fuzz.json", maps_dir); });
}

std::filesystem::path default_maps_dir() {
  const char* shared = std::getenv("VIGIL_SHARED_DIR");
  if (shared == nullptr) return {};
  const std::filesystem::path maps = std::filesystem::path(shared) / "maps";
  std::error_code ec;
  return std::filesystem::is_directory(maps, ec) ? maps : std::filesystem::path{};
}

}  // namespace vigil::fuzz
