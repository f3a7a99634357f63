// Typed geometry errors: a caller that can answer one case (a query point the mesh puts outside
// W, which RDS answers with a new draw, Sect. 5.2) catches exactly that type and lets every other
// failure through. Each derives from the standard exception it used to be, so broader handlers
// (the CLI's exit codes) are unchanged.
#pragma once

#include <stdexcept>

namespace vigil::geometry {

// A point that lies outside the workspace W (TriangleMesh::locate found no triangle).
struct OutsideWorkspace : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace vigil::geometry
