// Grids with prism boundary layers: Gmsh meshes the surfaces of the OpenCASCADE model, the prisms
// are extruded from the wall triangles (engine/mesh/prism_layer.hpp), the symmetry plane is
// remeshed around the layers' root outline (built-in kernel, one segment per given edge), and a
// discrete model made of the layers' top, the symmetry plane and the outer faces is filled with
// tetrahedra. The result merges the prisms and the tetrahedra (docs/geometry.md).
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/mesh/prism_layer.hpp"
#include "engine/mesh/quality.hpp"
#include "io/geometry/grid_detail.hpp"
#include "io/gmsh/gmsh_session.hpp"

namespace mtsflow::geometry::detail {
namespace {

namespace geo = gmsh::model::geo;
using mesh::Index;
using Tag = std::size_t;
using Triangle = std::array<Index, 3>;

// Every node of the current model, by tag.
std::map<Tag, Vec3> model_nodes() {
  std::vector<Tag> tags;
  std::vector<double> xyz, uv;
  gmsh::model::mesh::getNodes(tags, xyz, uv, -1, -1, true, false);
  std::map<Tag, Vec3> nodes;
  for (std::size_t i = 0; i < tags.size(); ++i)
    nodes[tags[i]] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return nodes;
}

std::vector<std::array<Tag, 3>> surface_triangles(const std::vector<int>& faces) {
  std::vector<std::array<Tag, 3>> out;
  for (int f : faces) {
    std::vector<Tag> elements, nodes;
    gmsh::model::mesh::getElementsByType(2, elements, nodes, f);
    for (std::size_t e = 0; e < elements.size(); ++e)
      out.push_back({nodes[3 * e], nodes[3 * e + 1], nodes[3 * e + 2]});
  }
  return out;
}

// Mesh edges on the boundary curves of `faces` (edges shared by two of the faces dropped).
std::vector<std::array<Tag, 2>> boundary_segments(const std::vector<int>& faces) {
  std::map<std::pair<Tag, Tag>, int> count;
  std::vector<std::array<Tag, 2>> segments;
  for (int f : faces) {
    gmsh::vectorpair curves;
    gmsh::model::getBoundary({{2, f}}, curves, false, false, false);
    for (const auto& [dim, curve] : curves) {
      std::vector<Tag> elements, nodes;
      gmsh::model::mesh::getElementsByType(1, elements, nodes, std::abs(curve));
      for (std::size_t e = 0; e < elements.size(); ++e) {
        segments.push_back({nodes[2 * e], nodes[2 * e + 1]});
        ++count[std::minmax(nodes[2 * e], nodes[2 * e + 1])];
      }
    }
  }
  std::erase_if(segments, [&](const auto& s) { return count[std::minmax(s[0], s[1])] > 1; });
  return segments;
}

// Orients the triangles consistently across their shared edges, then each connected piece so
// that it encloses a positive volume with the plane y = 0 (sum of y_c S_y): outward from the
// body, into the fluid.
void orient_outward(std::span<const Vec3> x, std::vector<Triangle>& tri,
                    const std::string& context) {
  std::map<std::pair<Index, Index>, std::vector<Index>> edge_triangles;
  for (Index t = 0; t < static_cast<Index>(tri.size()); ++t)
    for (int k = 0; k < 3; ++k)
      edge_triangles[std::minmax(tri[t][k], tri[t][(k + 1) % 3])].push_back(t);
  auto has_edge = [&](Index t, Index a, Index b) {  // t traverses a -> b
    for (int k = 0; k < 3; ++k)
      if (tri[t][k] == a && tri[t][(k + 1) % 3] == b) return true;
    return false;
  };
  std::vector<int> piece(tri.size(), -1);
  int pieces = 0;
  for (Index seed = 0; seed < static_cast<Index>(tri.size()); ++seed) {
    if (piece[seed] >= 0) continue;
    std::vector<Index> stack{seed}, members;
    piece[seed] = pieces;
    while (!stack.empty()) {
      const Index t = stack.back();
      stack.pop_back();
      members.push_back(t);
      for (int k = 0; k < 3; ++k) {
        const Index a = tri[t][k], b = tri[t][(k + 1) % 3];
        const auto& around = edge_triangles[std::minmax(a, b)];
        if (around.size() > 2) throw RunError(context + ": the wall triangulation is not manifold");
        for (Index s : around) {
          if (s == t) continue;
          if (piece[s] < 0) {
            if (has_edge(s, a, b)) std::swap(tri[s][1], tri[s][2]);
            piece[s] = pieces;
            stack.push_back(s);
          } else if (has_edge(s, a, b)) {
            throw RunError(context + ": the wall surface is not orientable");
          }
        }
      }
    }
    double volume = 0.0;
    for (Index t : members) {
      const Vec3 &a = x[tri[t][0]], &b = x[tri[t][1]], &c = x[tri[t][2]];
      volume += (a.y + b.y + c.y) / 3.0 * 0.5 * cross(b - a, c - a).y;
    }
    if (volume < 0.0)
      for (Index t : members) std::swap(tri[t][1], tri[t][2]);
    ++pieces;
  }
}

// Closed chains of segments (node pairs), each as a list of (segment, forward) in order.
std::vector<std::vector<std::pair<std::size_t, bool>>> chain_loops(
    const std::vector<std::array<Index, 2>>& seg, const std::string& context) {
  std::map<Index, std::vector<std::size_t>> at;
  for (std::size_t s = 0; s < seg.size(); ++s) {
    at[seg[s][0]].push_back(s);
    at[seg[s][1]].push_back(s);
  }
  for (const auto& [node, list] : at)
    if (list.size() != 2) throw RunError(context + ": the symmetry plane's outline is not closed");
  std::vector<char> used(seg.size(), 0);
  std::vector<std::vector<std::pair<std::size_t, bool>>> loops;
  for (std::size_t first = 0; first < seg.size(); ++first) {
    if (used[first]) continue;
    std::vector<std::pair<std::size_t, bool>> loop;
    std::size_t s = first;
    Index node = seg[s][0];
    while (!used[s]) {
      used[s] = 1;
      const bool forward = seg[s][0] == node;
      loop.push_back({s, forward});
      node = forward ? seg[s][1] : seg[s][0];
      const auto& next = at[node];
      s = next[0] == s ? next[1] : next[0];
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

using PointKey = std::tuple<double, double, double>;
PointKey key(const Vec3& p) {
  return {p.x, p.y, p.z};
}

// Triangles of the plane y = 0 bounded by the given outline segments (global point ids), with
// one mesh edge per segment. New interior points are appended to `points`.
std::vector<Triangle> remesh_symmetry(const std::vector<std::array<Index, 2>>& outline,
                                      std::vector<Vec3>& points, const SizeFunction& size,
                                      const std::string& context) {
  gmsh::model::add("symmetry_with_layers");
  std::map<Index, int> point_tag;
  for (const auto& s : outline)
    for (Index p : s)
      if (!point_tag.count(p))
        point_tag[p] = geo::addPoint(points[p].x, points[p].y, points[p].z, 0.0);
  std::vector<int> line(outline.size());
  for (std::size_t s = 0; s < outline.size(); ++s) {
    line[s] = geo::addLine(point_tag[outline[s][0]], point_tag[outline[s][1]]);
    geo::mesh::setTransfiniteCurve(line[s], 2);
  }
  std::vector<int> loops;
  std::vector<double> extent;
  for (const auto& chain : chain_loops(outline, context)) {
    std::vector<int> curves;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [s, forward] : chain) {
      curves.push_back(forward ? line[s] : -line[s]);
      lo = std::min(lo, points[outline[s][0]].x);
      hi = std::max(hi, points[outline[s][0]].x);
    }
    loops.push_back(geo::addCurveLoop(curves));
    extent.push_back(hi - lo);
  }
  // The outer loop (the far-field rectangle) first, the holes after it.
  const auto outer = std::max_element(extent.begin(), extent.end()) - extent.begin();
  std::rotate(loops.begin(), loops.begin() + outer, loops.begin() + outer + 1);
  const int surface = geo::addPlaneSurface(loops);
  geo::synchronize();
  gmsh::model::mesh::setSizeCallback([size](int, int, double x, double y, double z) {
    return size(Vec3{x, y, z});
  });
  gmsh::model::mesh::generate(2);

  std::map<PointKey, Index> by_position;
  for (const auto& [p, tag] : point_tag) by_position[key(points[p])] = p;
  std::vector<Tag> tags;
  std::vector<double> xyz, uv;
  gmsh::model::mesh::getNodes(tags, xyz, uv, 2, surface, true, false);
  std::map<Tag, Index> index;
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const Vec3 p{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    if (auto it = by_position.find(key(p)); it != by_position.end()) {
      index[tags[i]] = it->second;
    } else {
      index[tags[i]] = static_cast<Index>(points.size());
      points.push_back(p);
    }
  }
  std::vector<Triangle> out;
  for (const auto& t : surface_triangles({surface}))
    out.push_back({index.at(t[0]), index.at(t[1]), index.at(t[2])});
  if (out.empty()) throw RunError(context + ": the symmetry plane got no triangles");
  return out;
}

// Tetrahedra filling the closed triangulated surface `boundary` (global point ids); new interior
// points are appended to `points`.
std::vector<std::array<Index, 4>> fill_with_tetrahedra(const std::vector<Triangle>& boundary,
                                                       std::vector<Vec3>& points,
                                                       const SizeFunction& size,
                                                       const std::string& context) {
  gmsh::model::add("volume_outside_layers");
  // One discrete surface per closed shell (shells share no point); the largest is the outside.
  std::map<Index, Index> parent;
  auto root = [&](Index p) {
    while (parent.at(p) != p) p = parent[p] = parent.at(parent.at(p));
    return p;
  };
  for (const auto& t : boundary)
    for (Index p : t) parent.emplace(p, p);
  for (const auto& t : boundary)
    for (int k = 1; k < 3; ++k) parent[root(t[k])] = root(t[0]);
  std::map<Index, std::vector<std::size_t>> shell_triangles;
  for (std::size_t t = 0; t < boundary.size(); ++t)
    shell_triangles[root(boundary[t][0])].push_back(t);
  std::vector<int> surfaces;
  std::vector<double> diagonal;
  std::size_t element_tag = 1;
  for (const auto& [shell, list] : shell_triangles) {
    const int surface = gmsh::model::addDiscreteEntity(2);
    std::vector<Index> used;
    for (std::size_t t : list) used.insert(used.end(), boundary[t].begin(), boundary[t].end());
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::vector<Tag> node_tags;
    std::vector<double> xyz;
    Vec3 lo = points[used[0]], hi = lo;
    for (Index p : used) {
      node_tags.push_back(static_cast<Tag>(p) + 1);
      xyz.insert(xyz.end(), {points[p].x, points[p].y, points[p].z});
      lo = {std::min(lo.x, points[p].x), std::min(lo.y, points[p].y), std::min(lo.z, points[p].z)};
      hi = {std::max(hi.x, points[p].x), std::max(hi.y, points[p].y), std::max(hi.z, points[p].z)};
    }
    gmsh::model::mesh::addNodes(2, surface, node_tags, xyz);
    std::vector<Tag> element_tags, element_nodes;
    for (std::size_t t : list) {
      element_tags.push_back(element_tag++);
      for (Index p : boundary[t]) element_nodes.push_back(static_cast<Tag>(p) + 1);
    }
    gmsh::model::mesh::addElementsByType(surface, 2, element_tags, element_nodes);
    surfaces.push_back(geo::addSurfaceLoop({surface}));
    diagonal.push_back(norm(hi - lo));
  }
  const auto outside = std::max_element(diagonal.begin(), diagonal.end()) - diagonal.begin();
  std::rotate(surfaces.begin(), surfaces.begin() + outside, surfaces.begin() + outside + 1);
  const int volume = geo::addVolume(surfaces);
  geo::synchronize();
  gmsh::model::mesh::setSizeCallback([size](int, int, double x, double y, double z) {
    return size(Vec3{x, y, z});
  });
  gmsh::model::mesh::generate(3);

  // Gmsh may renumber the nodes: its boundary nodes are found by position.
  std::map<PointKey, Index> by_position;
  for (const auto& [p, up] : parent) by_position[key(points[p])] = p;
  std::map<Tag, Index> index;
  std::vector<Tag> tags;
  std::vector<double> xyz_out, uv;
  gmsh::model::mesh::getNodes(tags, xyz_out, uv, 2, -1, true, false);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const auto it = by_position.find(key({xyz_out[3 * i], xyz_out[3 * i + 1], xyz_out[3 * i + 2]}));
    if (it == by_position.end())
      throw RunError(context + ": Gmsh changed the surface mesh outside the prism layers");
    index[tags[i]] = it->second;
  }
  gmsh::model::mesh::getNodes(tags, xyz_out, uv, 3, volume, false, false);
  for (std::size_t i = 0; i < tags.size(); ++i) {
    index[tags[i]] = static_cast<Index>(points.size());
    points.push_back({xyz_out[3 * i], xyz_out[3 * i + 1], xyz_out[3 * i + 2]});
  }
  std::vector<Tag> tets, tet_nodes;
  gmsh::model::mesh::getElementsByType(4, tets, tet_nodes, volume);
  if (tets.empty()) throw RunError(context + ": Gmsh made no tetrahedra outside the layers");
  std::vector<std::array<Index, 4>> out(tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) {
    for (int k = 0; k < 4; ++k) {
      const auto it = index.find(tet_nodes[4 * e + k]);
      if (it == index.end())
        throw RunError(context +
                       ": a tetrahedron uses a node that is neither inside nor on the "
                       "boundary");
      out[e][k] = it->second;
    }
  }
  return out;
}

}  // namespace

mesh::Mesh mesh_with_boundary_layer(const io::GmshSession& session, const BoundaryLayerSpec& bl,
                                    const LayeredFaces& faces, const SizeFunction& size,
                                    double fan_length_m, const std::string& context) {
  io::gmsh_guard(context + ": Gmsh failed to mesh the surfaces; check the wing/store parameters",
                 [] { gmsh::model::mesh::generate(2); });
  if (const std::string errors = session.logged_errors(); !errors.empty())
    throw InputError(context + ": Gmsh failed to mesh the surfaces: " + errors);

  // The OpenCASCADE model's surface meshes, renumbered: wall points first, then outer points.
  const std::map<Tag, Vec3> nodes = model_nodes();
  const auto wall_tri_tags = surface_triangles(faces.wall);
  const auto outer_tri_tags = surface_triangles(faces.outer);
  const auto outline_tags = boundary_segments(faces.symmetry);
  std::map<Tag, Index> wall_index;
  for (const auto& t : wall_tri_tags)
    for (Tag n : t) wall_index.emplace(n, 0);
  std::vector<Vec3> wall;
  for (auto& [tag, i] : wall_index) {
    i = static_cast<Index>(wall.size());
    wall.push_back(nodes.at(tag));
  }
  std::vector<Triangle> wall_tri;
  for (const auto& t : wall_tri_tags)
    wall_tri.push_back({wall_index.at(t[0]), wall_index.at(t[1]), wall_index.at(t[2])});
  orient_outward(wall, wall_tri, context);

  // Wall points on the symmetry plane march inside it.
  std::vector<Vec3> planes(wall.size());
  for (const auto& s : outline_tags)
    for (Tag n : s)
      if (auto it = wall_index.find(n); it != wall_index.end()) planes[it->second] = {0, 1, 0};

  mesh::PrismLayerSpec spec;
  spec.first_height_m = bl.first_cell_height_m;
  spec.growth = bl.growth;
  spec.layers = bl.layers;
  spec.fan_length_m = fan_length_m;
  const mesh::PrismLayers layers = [&] {
    try {
      return mesh::extrude_prism_layers(wall, wall_tri, spec, planes);
    } catch (const InputError& e) {
      throw InputError(context + ": " + e.what() + " (boundary_layer.*)");
    }
  }();

  // Global points: wall, layers, outer, then what the remeshing adds.
  std::vector<Vec3> points = wall;
  points.insert(points.end(), layers.points.begin(), layers.points.end());
  std::map<Tag, Index> outer_index;
  for (const auto& t : outer_tri_tags)
    for (Tag n : t)
      if (!outer_index.count(n)) {
        outer_index[n] = static_cast<Index>(points.size());
        points.push_back(nodes.at(n));
      }
  auto lifted_or_outer = [&](Tag n) {
    if (auto it = wall_index.find(n); it != wall_index.end())
      return layers.point_index(it->second, bl.layers);
    if (auto it = outer_index.find(n); it != outer_index.end()) return it->second;
    throw RunError(context + ": a symmetry-plane edge is neither on the wall nor on the outer box");
  };
  std::vector<std::array<Index, 2>> outline;
  std::vector<std::array<Index, 2>> root_edges;  // wall edges in the symmetry plane
  for (const auto& s : outline_tags) {
    outline.push_back({lifted_or_outer(s[0]), lifted_or_outer(s[1])});
    if (wall_index.count(s[0]) && wall_index.count(s[1]))
      root_edges.push_back({wall_index.at(s[0]), wall_index.at(s[1])});
  }

  std::vector<Triangle> symmetry_tri, outer_tri;
  for (const auto& t : outer_tri_tags)
    outer_tri.push_back({outer_index.at(t[0]), outer_index.at(t[1]), outer_index.at(t[2])});
  std::vector<std::array<Index, 4>> tets;
  io::gmsh_guard(context + ": Gmsh failed to mesh outside the prism layers (boundary_layer.*)",
                 [&] {
                   if (!outline.empty())
                     symmetry_tri = remesh_symmetry(outline, points, size, context);
                   std::vector<Triangle> closed = layers.top;
                   closed.insert(closed.end(), symmetry_tri.begin(), symmetry_tri.end());
                   closed.insert(closed.end(), outer_tri.begin(), outer_tri.end());
                   tets = fill_with_tetrahedra(closed, points, size, context);
                 });
  if (const std::string errors = session.logged_errors(); !errors.empty())
    throw InputError(context + ": Gmsh failed to mesh outside the prism layers: " + errors);

  // Merge: prisms then tetrahedra; markers wall, symmetry (triangles and the prisms' side quads),
  // outer.
  mesh::Mesh out;
  const std::size_t layer_cells =
      layers.prisms.size() + layers.pyramids.size() + layers.tets.size();
  const std::size_t layer_slots =
      6 * layers.prisms.size() + 5 * layers.pyramids.size() + 4 * layers.tets.size();
  out.reserve(static_cast<Index>(points.size()), static_cast<Index>(layer_cells + tets.size()),
              static_cast<Index>(layer_slots + 4 * tets.size()));
  mesh::append_prism_layers(out, wall, layers);
  for (std::size_t p = wall.size() + layers.points.size(); p < points.size(); ++p)
    out.add_point(points[p]);
  for (const auto& t : tets) out.add_cell(mesh::CellType::tet, t);
  for (const auto& t : wall_tri) out.add_boundary_face(faces.wall_name, t);
  if (!faces.symmetry.empty()) {
    for (const auto& t : symmetry_tri) out.add_boundary_face(faces.symmetry_name, t);
    for (const auto& [a, b] : root_edges)
      for (int k = 0; k < bl.layers; ++k) {
        const std::array<Index, 4> quad{layers.point_index(a, k), layers.point_index(b, k),
                                        layers.point_index(b, k + 1), layers.point_index(a, k + 1)};
        // A pinned end (the trailing edge) collapses the quad into a triangle, or to nothing.
        std::vector<Index> face;
        for (int q = 0; q < 4; ++q)
          if (face.empty() || (quad[q] != face.back() && (q < 3 || quad[q] != face.front())))
            face.push_back(quad[q]);
        if (face.size() >= 3) out.add_boundary_face(faces.symmetry_name, face);
      }
  }
  for (const auto& t : outer_tri) out.add_boundary_face(faces.outer_name, t);
  const mesh::QualityReport q = mesh::summarize_quality(out, mesh::compute_cell_quality(out));
  mesh::require_no_inverted(q, context);
  return out;
}

}  // namespace mtsflow::geometry::detail
