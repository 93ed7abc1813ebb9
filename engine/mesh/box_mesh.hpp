#pragma once
// Structured box meshes of every element type and of mixed types, used by tests, benchmarks and
// simple cases. Markers: xmin, xmax, ymin, ymax, zmin, zmax.
#include <array>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"

namespace mtsflow::mesh {

/// How each hexahedral block of the box is filled.
enum class BoxPattern {
  tet,      ///< 6 tetrahedra per block (Kuhn split, conforming everywhere)
  pyramid,  ///< 6 pyramids per block about an added centre vertex
  prism,    ///< 2 prisms per block, split along the same diagonal in every z-column
  hex,      ///< 1 hexahedron per block
  mixed  ///< columns of hexes, prisms and pyramid blocks whose interior quads are split into tets
};

struct BoxSpec {
  Vec3 min_m{0.0, 0.0, 0.0};
  Vec3 max_m{1.0, 1.0, 1.0};
  std::array<int, 3> cells{4, 4, 4};
  BoxPattern pattern = BoxPattern::tet;
  /// Random displacement of interior vertices as a fraction of the block size (deterministic).
  double perturbation = 0.0;
};

Mesh make_box_mesh(const BoxSpec& spec);

}  // namespace mtsflow::mesh
