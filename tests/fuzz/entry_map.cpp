#include "tests/fuzz/entry_points.hpp"

#include "tests/fuzz/expecting_input_errors.hpp"
#include "geometry/free_space/workspace.hpp"
#include "geometry/map/map.hpp"

namespace vigil::fuzz {

void map_input(std::string_view bytes) {
  expecting_input_errors([&] {
    const geometry::Map map = geometry::parse_map(bytes, "fuzz.txt");
    (void)geometry::make_workspace(map);
  });
}

}  // namespace vigil::fuzz
