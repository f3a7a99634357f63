// A map as read from a TriVis-format file (../shared/maps/README.md): an outer border and
// obstacle holes, in metres after [SCALE]. Loading validates the geometry and reports every
// problem as "FILE:LINE: problem" through vigil::InputError.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/polygon.hpp"

namespace vigil::geometry {

struct Map {
  std::string name;         // file stem, or the generator's name
  Ring border;              // counter-clockwise
  std::vector<Ring> holes;  // clockwise
  std::string source = {};  // the file it was read from, or the generated:KIND:SEED spec (for messages)
};

// Warnings raised while cleaning (repeated consecutive vertices, exactly collinear vertices).
// The file's own vertex count is kept because the README's map table counts vertices as read
// (potholes.txt: 154 read, 153 after its one collinear vertex is removed).
struct LoadReport {
  std::vector<std::string> warnings;  // each "SOURCE:LINE: what was cleaned"
  int raw_vertices = 0;               // border plus holes as read, before cleaning
  int removed_vertices = 0;           // repeated or exactly collinear vertices dropped
};

// Parses the TriVis "simple" polygon format. `source` names the input in messages.
// Throws vigil::InputError on any problem listed in the README.
Map parse_map(std::string_view text, const std::string& source, LoadReport* report = nullptr);
Map load_map(const std::filesystem::path& path, LoadReport* report = nullptr);

// Writes [SCALE] 1 and coordinates in shortest round-trip form, so parse(format(m)) == m.
std::string format_map(const Map& map);
void save_map(const Map& map, const std::filesystem::path& path);

// Validates ring sizes, simplicity, hole containment and hole disjointness of an in-memory map
// (used by the loader, the generators and the filter). Throws InputError naming `source`.
void validate_map(const Map& map, const std::string& source);

struct MapInfo {
  double width = 0, height = 0;  // bounding box of the border
  int holes = 0;
  int vertices = 0;      // border plus holes, as held in memory (after cleaning)
  int raw_vertices = 0;  // as read from the file (equals `vertices` for in-memory maps)
  double free_area = 0;  // border area minus hole areas
};
MapInfo map_info(const Map& map);
// Same, with raw_vertices taken from the load report of the file the map came from.
MapInfo map_info(const Map& map, const LoadReport& report);

}  // namespace vigil::geometry
