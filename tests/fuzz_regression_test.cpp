// Replays every input the fuzzers ever crashed on (tests/data/fuzz/<target>/) and the hand-written
// seeds (tests/fuzz/seeds/<target>/) through the same entry points as the libFuzzer targets, in
// the normal build: each must end in a result or an InputError/ParamError (which the entry points
// swallow), never in another exception or a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tests/fuzz/entry_points.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs_of(const std::string& target) {
  std::vector<fs::path> files;
  for (const fs::path& dir : {fs::path(VIGIL_TEST_DATA) / "fuzz" / target,
                              fs::path(VIGIL_TEST_DATA) / ".." / "fuzz" / "seeds" / target}) {
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, EveryStoredInputEndsInAResultOrAnInputError) {
  const std::vector<fs::path> files = inputs_of(GetParam());
  ASSERT_FALSE(files.empty()) << "no seeds for target " << GetParam();
  for (const fs::path& file : files) {
    const std::string bytes = vigil::test::read_text(file);
    try {
      vigil::fuzz::run_target(GetParam(), bytes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << ": escaped with " << e.what();
    } catch (...) {
      ADD_FAILURE() << file << ": escaped with a non-std exception";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegression, ::testing::ValuesIn(vigil::fuzz::target_names()),
                         [](const auto& info) { return info.param; });

}  // namespace
