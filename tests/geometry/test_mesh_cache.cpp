// The grid cache: hits on the second call, misses when any input changes; generation is
// deterministic (a fresh run gives the cached file byte for byte).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "geometry_test_support.hpp"
#include "io/geometry/section_table.hpp"

namespace mtsflow::geometry {
namespace {

bool same_mesh(const mesh::Mesh& a, const mesh::Mesh& b) {
  if (a.point_count() != b.point_count() || a.cell_count() != b.cell_count() ||
      a.boundary_face_count() != b.boundary_face_count())
    return false;
  for (mesh::Index i = 0; i < a.point_count(); ++i) {
    if (!(a.point(i) == b.point(i))) return false;
  }
  const auto na = a.cell_nodes(), nb = b.cell_nodes();
  return std::equal(na.begin(), na.end(), nb.begin(), nb.end());
}

TEST(MeshCache, SecondCallHitsAndGenerationIsDeterministic) {
  const auto dir = test::scratch("cache_hit");
  const ReferenceGeometry g{};
  const CachedGrid first = cached_grid(GridKind::store, g, MeshLevel::coarse, dir);
  EXPECT_FALSE(first.from_cache);
  ASSERT_TRUE(std::filesystem::is_regular_file(first.msh_file));
  EXPECT_EQ(first.msh_file, cached_grid_file(GridKind::store, g, MeshLevel::coarse, dir));
  const CachedGrid second = cached_grid(GridKind::store, g, MeshLevel::coarse, dir);
  EXPECT_TRUE(second.from_cache);
  EXPECT_EQ(second.input_hash, first.input_hash);
  EXPECT_TRUE(same_mesh(first.mesh, second.mesh));  // binary .msh round-trips exactly
  // The shared test cache was written by another generation (maybe another process): the same
  // bytes.
  test::coarse_grid(GridKind::store);
  const auto shared = cached_grid_file(GridKind::store, g, MeshLevel::coarse,
                                       std::filesystem::path(MTSFLOW_TEST_TMP) / "cache");
  EXPECT_EQ(read_file_bytes(shared), read_file_bytes(first.msh_file));
}

TEST(MeshCache, AnyChangedInputMisses) {
  const ReferenceGeometry base{};
  const auto dir = std::filesystem::path(MTSFLOW_TEST_TMP) / "cache";
  std::vector<std::function<void(ReferenceGeometry&)>> edits{
      [](ReferenceGeometry& g) { g.wing.root_chord_m += 1e-9; },
      [](ReferenceGeometry& g) { g.wing.tip_leading_edge_x_m += 1e-9; },
      [](ReferenceGeometry& g) { g.store.wing_thickness_m *= 1.01; },
      [](ReferenceGeometry& g) { g.store.nose_position_m.z -= 0.01; },
      [](ReferenceGeometry& g) { g.store.pitch_deg = 1.0; },
      [](ReferenceGeometry& g) { g.fall_path.depth_m = 6.0; },
      [](ReferenceGeometry& g) { g.farfield_root_chords = 12.0; },
      [](ReferenceGeometry& g) { g.store_grid_gap_lengths = 0.6; },
  };
  std::set<std::uint64_t> hashes{grid_input_hash(GridKind::store, base, MeshLevel::coarse)};
  for (auto& edit : edits) {
    ReferenceGeometry g = base;
    edit(g);
    EXPECT_TRUE(hashes.insert(grid_input_hash(GridKind::store, g, MeshLevel::coarse)).second);
    EXPECT_FALSE(
        std::filesystem::exists(cached_grid_file(GridKind::store, g, MeshLevel::coarse, dir)));
  }
  EXPECT_TRUE(hashes.insert(grid_input_hash(GridKind::store, base, MeshLevel::medium)).second);
  EXPECT_TRUE(
      hashes.insert(grid_input_hash(GridKind::store_alone, base, MeshLevel::coarse)).second);
  EXPECT_EQ(grid_input_hash(GridKind::store, base, MeshLevel::coarse),
            grid_input_hash(GridKind::store, ReferenceGeometry{}, MeshLevel::coarse));
}

TEST(MeshCache, SectionFileContentsAreHashed) {
  const auto dir = test::scratch("cache_section");
  const auto copy = dir / "section.csv";
  std::filesystem::copy_file(ReferenceGeometry{}.wing.section_file, copy);
  ReferenceGeometry g{};
  g.wing.section_file = copy;
  const auto before = grid_input_hash(GridKind::wing_alone, g, MeshLevel::coarse);
  std::ofstream(copy, std::ios::app) << "# a comment changes the bytes\n";
  EXPECT_NE(grid_input_hash(GridKind::wing_alone, g, MeshLevel::coarse), before);
}

}  // namespace
}  // namespace mtsflow::geometry
