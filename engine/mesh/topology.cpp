#include "engine/mesh/topology.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <limits>

#include "engine/core/error.hpp"

namespace mtsflow::mesh {
namespace {

using FaceKey = std::array<Index, 4>;  // sorted vertex ids, padded with the largest Index

FaceKey face_key(std::span<const Index> v) {
  FaceKey k;
  k.fill(std::numeric_limits<Index>::max());
  std::copy(v.begin(), v.end(), k.begin());
  for (std::size_t a = 1; a < v.size(); ++a)  // insertion sort of at most 4 ids
    for (std::size_t b = a; b > 0 && k[b - 1] > k[b]; --b) std::swap(k[b - 1], k[b]);
  return k;
}

struct CellFace {
  FaceKey key;
  Index cell;
  std::uint8_t local;
  bool operator<(const CellFace& o) const {
    return key != o.key ? key < o.key : (cell != o.cell ? cell < o.cell : local < o.local);
  }
};

std::vector<CellFace> all_cell_faces(const Mesh& mesh) {
  std::vector<CellFace> faces;
  std::size_t count = 0;
  for (CellType t : mesh.cell_types()) count += topology(t).faces.size();
  faces.reserve(count);
  for (Index c = 0; c < mesh.cell_count(); ++c) {
    const auto nodes = mesh.cell(c);
    const auto& topo = topology(mesh.cell_type(c));
    for (std::size_t f = 0; f < topo.faces.size(); ++f) {
      const LocalFace& lf = topo.faces[f];
      std::array<Index, 4> v{};
      for (int i = 0; i < lf.size; ++i) v[i] = nodes[lf.v[i]];
      faces.push_back(
          {face_key(std::span<const Index>(v.data(), lf.size)), c, static_cast<std::uint8_t>(f)});
    }
  }
  tbb::parallel_sort(faces.begin(), faces.end());
  return faces;
}

ExteriorFace exterior_face(const Mesh& mesh, const CellFace& cf) {
  const LocalFace& lf = topology(mesh.cell_type(cf.cell)).faces[cf.local];
  const auto nodes = mesh.cell(cf.cell);
  ExteriorFace e{cf.cell, lf.size, {}};
  e.vertices.fill(-1);
  for (int i = 0; i < lf.size; ++i) e.vertices[i] = nodes[lf.v[i]];
  return e;
}

}  // namespace

std::vector<ExteriorFace> find_exterior_faces(const Mesh& mesh) {
  const std::vector<CellFace> faces = all_cell_faces(mesh);
  std::vector<ExteriorFace> exterior;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2) {
      throw InputError("non-manifold mesh: a face of cell " + std::to_string(faces[i].cell) +
                       " is shared by " + std::to_string(j - i) + " cells");
    }
    if (j - i == 1) exterior.push_back(exterior_face(mesh, faces[i]));
    i = j;
  }
  return exterior;
}

BoundaryReport prepare_boundary(Mesh& mesh, const std::string& source) {
  const std::vector<ExteriorFace> exterior = find_exterior_faces(mesh);
  std::vector<std::pair<FaceKey, Index>> keys(exterior.size());
  for (std::size_t i = 0; i < exterior.size(); ++i)
    keys[i] = {face_key(std::span<const Index>(exterior[i].vertices.data(), exterior[i].size)),
               static_cast<Index>(i)};
  std::sort(keys.begin(), keys.end());

  BoundaryReport report;
  std::vector<char> covered(exterior.size(), 0);
  for (Index f = 0; f < mesh.boundary_face_count(); ++f) {
    const auto v = mesh.boundary_face(f);
    const FaceKey k = face_key(v);
    auto it = std::lower_bound(keys.begin(), keys.end(), std::pair{k, Index{-1}});
    const std::string where = source + ": boundary face " + std::to_string(f) + " on marker '" +
                              mesh.marker_name(mesh.boundary_face_marker(f)) + "'";
    if (it == keys.end() || it->first != k)
      throw InputError(where + " is not an exterior face of any cell (interior or stray face)");
    if (covered[it->second]++)
      throw InputError(where + " is tagged twice (duplicate boundary face)");
    const ExteriorFace& e = exterior[it->second];
    const auto outward = std::span<const Index>(e.vertices.data(), e.size);
    if (!std::equal(v.begin(), v.end(), outward.begin())) {
      // Same vertices, keep the orientation the cell gives (outward).
      if (!std::is_permutation(v.begin(), v.end(), outward.begin())) throw std::logic_error("key");
      // Count a reorientation only if the cyclic order was reversed.
      const auto pos = std::find(outward.begin(), outward.end(), v[0]) - outward.begin();
      const bool same_cycle = outward[(pos + 1) % e.size] == v[1];
      if (!same_cycle) ++report.reoriented_faces;
      mesh.set_boundary_face(f, outward);
    }
  }
  for (std::size_t i = 0; i < exterior.size(); ++i) {
    if (covered[i]) continue;
    mesh.add_boundary_face("untagged",
                           std::span<const Index>(exterior[i].vertices.data(), exterior[i].size));
    ++report.untagged_faces;
  }
  return report;
}

}  // namespace mtsflow::mesh
