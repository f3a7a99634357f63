#include "tests/fuzz/entry_points.hpp"

#include "tests/fuzz/expecting_input_errors.hpp"
#include "cli/guard_file.hpp"

namespace vigil::fuzz {

void guards_input(std::string_view bytes) {
  expecting_input_errors([&] { (void)cli::parse_guards(bytes, "fuzz.json"); });
}

}  // namespace vigil::fuzz
