// libFuzzer target for the config input (see entry_points.hpp); built by scripts/fuzz.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "tests/fuzz/entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path maps_dir = vigil::fuzz::default_maps_dir();
  vigil::fuzz::config_input(std::string_view(reinterpret_cast<const char*>(data), size), maps_dir);
  return 0;
}
