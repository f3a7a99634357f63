// The parse-and-validate paths the libFuzzer targets drive (tests/fuzz/fuzz_*.cpp) and the
// regression test replays (tests/fuzz_regression_test.cpp): one function per input format, taking
// the raw bytes of a file. Bad input must end in InputError or ParamError, which these functions
// swallow; any other exception escapes, and a crash or sanitizer report aborts.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace vigil::fuzz {

// TriVis map: parse_map (which validates), then make_workspace.
void map_input(std::string_view bytes);
// TSPLIB instance: parse_tsplib (which validates), then a few edge costs.
void tsplib_input(std::string_view bytes);
// Sweep config: parse_config_text with maps under `maps_dir` (see default_maps_dir).
void config_input(std::string_view bytes, const std::filesystem::path& maps_dir);
// Guard / solution JSON: cli::parse_guards.
void guards_input(std::string_view bytes);

// $VIGIL_SHARED_DIR/maps when that folder exists, else empty (a config's map files then fail to
// resolve, which is an InputError like any other).
std::filesystem::path default_maps_dir();

// The targets by name, as used for tests/data/fuzz/<target>/ and scripts/fuzz.
std::vector<std::string> target_names();
void run_target(const std::string& target, std::string_view bytes);

}  // namespace vigil::fuzz
