// Resolves a map specification as used on the command line and in configs: a file path
// (relative to a maps directory when one is given) or "generated:KIND:SEED" for a built-in map.
#pragma once

#include <filesystem>
#include <string>

#include "geometry/map/map.hpp"

namespace vigil::geometry {

Map resolve_map(const std::string& spec, const std::filesystem::path& maps_dir = {}, LoadReport* report = nullptr);

}  // namespace vigil::geometry
