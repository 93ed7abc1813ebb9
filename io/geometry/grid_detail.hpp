#pragma once
// Internal steps of the grid generators (io/geometry only): OpenCASCADE solids of the wing and
// store in the current Gmsh model, and the target edge-length functions.
#include <functional>
#include <string>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/mesh/mesh.hpp"
#include "io/geometry/geometry_spec.hpp"
#include "io/geometry/section_table.hpp"
#include "io/geometry/shapes.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::geometry::detail {

/// Wing solid (ruled between the root and tip sections, flat tip, root face in y = 0) in the
/// current model; returns its volume tag. Needs an open GmshSession.
int add_wing_solid(const WingSpec& wing, const SectionTable& section);

/// Store solid in its body frame (nose at the origin, axis +x, delta wing in z = 0); returns its
/// volume tag.
int add_store_solid(const StoreSpec& store);

struct Box {
  Vec3 lo, hi;
};

/// Target edge lengths of a background grid: fine on the wing (finer on its edges), a plateau
/// in the fall-path box, growing linearly with the distance from both, capped at far_m.
struct BackgroundSizes {
  WingSpec wing;
  double wing_m = 0, edge_m = 0, fall_m = 0, far_m = 0, growth = 0;
  bool fall_path = false;
  Box fall;
  double operator()(const Vec3& p) const;
};

/// Target edge lengths of a store grid: body_m on the body, plate_m on the delta wing, growing
/// linearly with the distance, capped at far_m.
struct StoreSizes {
  StoreSpec store;
  StorePlacement placement;
  double body_m = 0, plate_m = 0, far_m = 0, growth = 0;
  double operator()(const Vec3& p) const;
};

BackgroundSizes background_sizes(const ReferenceGeometry& g, MeshLevel level, bool fall_path);
StoreSizes store_sizes(const ReferenceGeometry& g, MeshLevel level, bool alone);

/// The fall-path refinement box (CFD frame), from the store's sampled surface.
Box fall_path_box(const ReferenceGeometry& g);
/// Bounding box of the store in the CFD frame (sampled surface points).
Box store_bounds(const StoreSpec& store);

/// Faces (tags in the current, synchronized OpenCASCADE model) of a grid with prism layers.
struct LayeredFaces {
  std::vector<int> wall, symmetry, outer;  ///< symmetry: faces in the plane y = 0, or none
  std::string wall_name, symmetry_name, outer_name;
};

using SizeFunction = std::function<double(const Vec3&)>;

/// A geometric progression of `intervals` spacings with ratio `ratio` (>= 1, growing from the
/// fine end).
struct Progression {
  int intervals = 1;
  double ratio = 1.0;
};

/// The progression from spacing h_start to about h_end along a curve of `length`: the count is
/// the rounded solution of h_start (q^n - 1) / (q - 1) = length with q^(n-1) = h_end / h_start,
/// the ratio then fitted so that the first spacing is h_start exactly. RunError if a spacing does
/// not fit the length.
Progression progression(double length, double h_start, double h_end);

/// Spacings of the structured wing surface (docs/geometry.md, "Wing surface for prism layers"):
/// first chordwise spacings at the leading and trailing edges (fractions of the local chord), the
/// chordwise spacing at the max-thickness line and the spanwise spacing at the root [m], and the
/// fan length of the prism layers' turning limit (PrismLayerSpec::fan_length_m).
struct WingSurfaceSpacing {
  double leading_edge_over_c = 0, max_thickness_m = 0, trailing_edge_over_c = 0, spanwise_m = 0;
  double fan_length_m = 0;
};
WingSurfaceSpacing wing_surface_spacing(MeshLevel level);

/// Makes the wing's four ruled faces (of `wing_faces`, in the synchronized model) transfinite:
/// chordwise progressions from the leading edge to the max-thickness line and from the trailing
/// edge to it, uniform spanwise; the flat tip face is left to the unstructured mesher.
void set_structured_wing_surface(const std::vector<int>& wing_faces, const WingSpec& wing,
                                 const WingSurfaceSpacing& spacing);

/// Meshes the model's surfaces, extrudes the prism layers from the wall triangles (points on
/// the symmetry plane march inside it), remeshes the symmetry plane around the layers' root
/// outline, fills the space between the layers' top, the symmetry plane and the outer faces with
/// tetrahedra (two more models in the same session) and merges: prisms, then tetrahedra;
/// markers wall (the wall triangles), symmetry (its triangles and the prisms' side quads), outer.
/// Every cell is checked (require_no_inverted). InputError naming `context` on failure.
/// fan_length_m: PrismLayerSpec::fan_length_m (0: the top edges stay within twice the wall edges).
mesh::Mesh mesh_with_boundary_layer(const io::GmshSession& session, const BoundaryLayerSpec& bl,
                                    const LayeredFaces& faces, const SizeFunction& size,
                                    double fan_length_m, const std::string& context);

}  // namespace mtsflow::geometry::detail
