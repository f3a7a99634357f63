// libFuzzer target for the tsplib input (see entry_points.hpp); built by scripts/fuzz.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "tests/fuzz/entry_points.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vigil::fuzz::tsplib_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
