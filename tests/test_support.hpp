// Helpers shared by the test executables: where ../shared is, and running the vigil binary.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace vigil::test {

// The shared data folder named by VIGIL_SHARED_DIR, if it exists.
inline std::optional<std::filesystem::path> shared_dir() {
  const char* env = std::getenv("VIGIL_SHARED_DIR");
  if (env == nullptr || !std::filesystem::is_directory(env)) return std::nullopt;
  return std::filesystem::path(env);
}

#define VIGIL_REQUIRE_SHARED(var)                                                              \
  const auto var##_opt = ::vigil::test::shared_dir();                                          \
  if (!var##_opt) GTEST_SKIP() << "VIGIL_SHARED_DIR is unset or missing: shared data absent"; \
  const std::filesystem::path var = *var##_opt

// The whole file as bytes ("" when it cannot be opened).
inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, interleaved
};

// Fails the current test (never skips) when the vigil executable is missing: every test file
// that runs it gets the build dependency in tests/CMakeLists.txt, so a missing binary is a bug.
#define VIGIL_REQUIRE_EXE() \
  ASSERT_TRUE(std::filesystem::exists(VIGIL_EXE)) << "vigil executable missing: " << VIGIL_EXE

// Runs a shell command line; its stdout (and whatever it sends to it) is the output.
inline CommandResult run_vigil_in_shell(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Runs `vigil ARGS` through the shell; ARGS is passed verbatim. A missing executable is a test
// failure (exit_code -1), not a skip.
inline CommandResult run_vigil(const std::string& args) {
  if (!std::filesystem::exists(VIGIL_EXE)) {
    ADD_FAILURE() << "vigil executable missing: " << VIGIL_EXE;
    return {};
  }
  return run_vigil_in_shell(std::string(VIGIL_EXE) + " " + args + " 2>&1");
}

}  // namespace vigil::test
