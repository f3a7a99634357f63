// Reading guard sets: JSON {"guards": [[x, y], ...]} in metres, the key the planners write.
#pragma once

#include <filesystem>
#include <vector>

#include "geometry/kernel.hpp"

namespace vigil::cli {

// Throws InputError naming the file (and line, for JSON syntax errors) on any problem.
std::vector<geometry::Point> load_guards(const std::filesystem::path& path);

}  // namespace vigil::cli
