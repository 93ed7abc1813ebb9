#include "io/gmsh/gmsh_model.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace mtsflow::io {
namespace {

using Tag = std::size_t;

std::optional<mesh::CellType> cell_type_of(int gmsh_type) {
  switch (gmsh_type) {
    case 4:
      return mesh::CellType::tet;
    case 5:
      return mesh::CellType::hex;
    case 6:
      return mesh::CellType::prism;
    case 7:
      return mesh::CellType::pyramid;
    default:
      return std::nullopt;
  }
}

// "10-node tetrahedron (Gmsh type 11): only linear elements are supported; ..."
[[noreturn]] void throw_unsupported(std::string_view source, int gmsh_type, int dim) {
  std::string name;
  int element_dim = 0, order = 0, node_count = 0, primary = 0;
  std::vector<double> local_coords;
  gmsh::model::mesh::getElementProperties(gmsh_type, name, element_dim, order, node_count,
                                          local_coords, primary);
  std::string family = name.substr(0, name.find(' '));
  for (char& c : family) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string message = std::string(source) + ": " + std::to_string(node_count) + "-node " +
                        family + " (Gmsh type " + std::to_string(gmsh_type) + "): ";
  if (order > 1) {
    message += "only linear elements are supported; re-mesh with Mesh.ElementOrder = 1";
  } else if (dim == 3) {
    message += "unsupported cell type; use tetrahedra, pyramids, prisms or hexahedra";
  } else {
    message += "unsupported boundary element; use triangles or quadrangles";
  }
  throw InputError(message);
}

// Sorted node tags with O(log n) lookup of their compact index.
class TagIndex {
 public:
  explicit TagIndex(std::vector<Tag> sorted) : tags_(std::move(sorted)) {}
  std::optional<mesh::Index> find(Tag tag) const {
    auto it = std::lower_bound(tags_.begin(), tags_.end(), tag);
    if (it == tags_.end() || *it != tag) return std::nullopt;
    return static_cast<mesh::Index>(it - tags_.begin());
  }
  const std::vector<Tag>& tags() const { return tags_; }

 private:
  std::vector<Tag> tags_;
};

struct CellBlock {
  mesh::CellType type;
  int vertex_count;
  std::vector<Tag> element_tags;
  std::vector<Tag> node_tags;
};

std::vector<CellBlock> read_cells(std::string_view source) {
  std::vector<int> types;
  std::vector<std::vector<Tag>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, 3, -1);
  std::vector<CellBlock> blocks;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (element_tags[i].empty()) continue;
    const auto type = cell_type_of(types[i]);
    if (!type) throw_unsupported(source, types[i], 3);
    blocks.push_back({*type, mesh::topology(*type).vertex_count, std::move(element_tags[i]),
                      std::move(node_tags[i])});
  }
  return blocks;
}

// The nodes used by the cells, in tag order, and their coordinates added to `out`.
TagIndex add_points(std::string_view source, const std::vector<CellBlock>& blocks,
                    mesh::Mesh& out) {
  std::vector<Tag> used;
  for (const auto& b : blocks) used.insert(used.end(), b.node_tags.begin(), b.node_tags.end());
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (used.size() > static_cast<std::size_t>(std::numeric_limits<mesh::Index>::max())) {
    throw InputError(std::string(source) + ": too many nodes (" + std::to_string(used.size()) +
                     ") for 32-bit indices");
  }
  std::vector<Tag> all_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(all_tags, coords, parametric, -1, -1, false, false);
  std::vector<std::size_t> order(all_tags.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return all_tags[a] < all_tags[b]; });
  std::size_t k = 0;
  for (Tag tag : used) {
    while (k < order.size() && all_tags[order[k]] < tag) ++k;
    if (k == order.size() || all_tags[order[k]] != tag) {
      throw InputError(std::string(source) + ": an element uses node " + std::to_string(tag) +
                       ", which is not defined");
    }
    const double* c = &coords[3 * order[k]];
    out.add_point({c[0], c[1], c[2]});
  }
  return TagIndex(std::move(used));
}

void add_cells(const std::vector<CellBlock>& blocks, const TagIndex& nodes, mesh::Mesh& out) {
  struct Ref {
    Tag tag;
    std::size_t block, position;
  };
  std::vector<Ref> refs;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (std::size_t e = 0; e < blocks[b].element_tags.size(); ++e) {
      refs.push_back({blocks[b].element_tags[e], b, e});
    }
  }
  std::sort(refs.begin(), refs.end(), [](const Ref& a, const Ref& b) { return a.tag < b.tag; });
  std::vector<mesh::Index> vertices;
  for (const auto& r : refs) {
    const auto& block = blocks[r.block];
    const auto n = static_cast<std::size_t>(block.vertex_count);
    vertices.clear();
    for (std::size_t v = 0; v < n; ++v) {
      vertices.push_back(*nodes.find(block.node_tags[r.position * n + v]));
    }
    out.add_cell(block.type, vertices);
  }
}

std::string group_name(int tag) {
  std::string name;
  gmsh::model::getPhysicalName(2, tag, name);
  return name.empty() ? "marker_" + std::to_string(tag) : name;
}

struct Face {
  Tag tag;
  std::vector<Tag> nodes;
};

std::vector<Face> group_faces(std::string_view source, int group) {
  std::vector<int> entities;
  gmsh::model::getEntitiesForPhysicalGroup(2, group, entities);
  std::vector<Face> faces;
  for (int entity : entities) {
    std::vector<int> types;
    std::vector<std::vector<Tag>> element_tags, node_tags;
    gmsh::model::mesh::getElements(types, element_tags, node_tags, 2, entity);
    for (std::size_t i = 0; i < types.size(); ++i) {
      if (element_tags[i].empty()) continue;
      if (types[i] != 2 && types[i] != 3) throw_unsupported(source, types[i], 2);
      const std::size_t n = types[i] == 2 ? 3 : 4;
      for (std::size_t e = 0; e < element_tags[i].size(); ++e) {
        faces.push_back({element_tags[i][e],
                         {node_tags[i].begin() + static_cast<std::ptrdiff_t>(e * n),
                          node_tags[i].begin() + static_cast<std::ptrdiff_t>(e * n + n)}});
      }
    }
  }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.tag < b.tag; });
  return faces;
}

void add_boundary(std::string_view source, const TagIndex& nodes, mesh::Mesh& out) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 2);
  if (groups.empty()) {
    throw InputError(std::string(source) +
                     ": missing physical groups: tag the boundary surfaces with Physical Surface");
  }
  std::sort(groups.begin(), groups.end());
  std::unordered_map<Tag, std::string> owner;  // face element tag -> marker, to catch overlaps
  std::vector<mesh::Index> vertices;
  for (const auto& [dim, group] : groups) {
    const std::string name = group_name(group);
    out.add_marker(name);
    for (const auto& face : group_faces(source, group)) {
      if (auto [it, fresh] = owner.emplace(face.tag, name); !fresh) {
        throw InputError(std::string(source) + ": surface element " + std::to_string(face.tag) +
                         " is in physical groups '" + it->second + "' and '" + name +
                         "'; each boundary face needs exactly one marker");
      }
      vertices.clear();
      for (Tag tag : face.nodes) {
        const auto index = nodes.find(tag);
        if (!index) {
          throw InputError(std::string(source) + ": boundary face " + std::to_string(face.tag) +
                           " of marker '" + name + "' uses node " + std::to_string(tag) +
                           ", which no 3-D element uses");
        }
        vertices.push_back(*index);
      }
      out.add_boundary_face(name, vertices);
    }
  }
}

}  // namespace

mesh::Mesh mesh_from_gmsh_model(const GmshSession& /*session*/, std::string_view source) {
  return gmsh_guard(std::string(source) + ": Gmsh error", [&] {
    const auto blocks = read_cells(source);
    if (blocks.empty()) {
      throw InputError(std::string(source) +
                       ": no 3-D elements (mesh the volume; if Physical Surfaces are defined, also "
                       "define a Physical Volume or set Mesh.SaveAll = 1)");
    }
    mesh::Mesh out;
    const TagIndex nodes = add_points(source, blocks, out);
    add_cells(blocks, nodes, out);
    add_boundary(source, nodes, out);
    return out;
  });
}

void write_msh(const GmshSession& /*session*/, const std::filesystem::path& file,
               MshEncoding encoding) {
  try {
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", encoding == MshEncoding::binary ? 1 : 0);
    gmsh::write(file.string());
  } catch (...) {
    std::string last;
    gmsh::logger::getLastError(last);
    throw RunError(file.string() + ": cannot write the Gmsh mesh: " + last);
  }
}

}  // namespace mtsflow::io
