// The participants of a coupled flow + structure run, built as `mtsflow run` builds them: the
// generalized forces the structure records (and integrates) are Phi^T F of the flow's pressure
// on its wall marker, computed here independently from the flow's state, the dual's boundary
// area shares and the tabulated mode shapes carried to the wall vertices by the plate spline.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "app/flow_participant.hpp"
#include "app/grids.hpp"
#include "app/structure_participant.hpp"
#include "coupled_box_case.hpp"
#include "engine/flow/gas.hpp"
#include "engine/structure/surface_modes.hpp"
#include "io/case/case.hpp"
#include "io/modes/modes_csv.hpp"

namespace {

namespace fs = std::filesystem;
using namespace mtsflow;

std::string case_text() {
  return test::coupled_box_case("participants", 1,
                                "initial = \"steady\"\ninitial_iterations = 40\n"
                                "initial_orders = 8.0\n") +
         test::floor_structure_table("");
}

TEST(CouplingParticipants, TheStructuresGeneralizedForcesArePhiTransposeFOfTheWallPressure) {
  const fs::path out = fs::path(MTSFLOW_TEST_TMP) / "coupling_participants";
  fs::remove_all(out);
  const io::Case c = io::parse_case(case_text(), out / "case.toml");
  std::vector<app::PreparedGrid> grids = app::build_grids(c, out / "mesh", {out / "cache", {}});
  const coupling::Clock clock{0, 0.0, c.step_s};
  auto flow = app::make_flow_participant(c, grids.front(), clock, out);
  auto structure = app::make_structure_participant(*c.structure, clock, out, flow.get());
  flow->start();  // the initial steady solve: a pressure field that is not uniform
  structure->start();
  std::vector<double> row;
  structure->record(row);
  ASSERT_EQ(row.size(), 4u + 4u + 3u + 4u);  // xi, xi_dot, energy and tips, Q
  const std::vector<double> q(row.end() - 4, row.end());

  // Independently: F_i = (p_i - p_inf) S_b,i on the floor's vertices, Q_j = sum_i F_i . Phi_j.
  const app::PreparedGrid& g = flow->grid();
  const mesh::BoundaryMetrics* floor = nullptr;
  for (const mesh::BoundaryMetrics& b : g.dual.boundary)
    if (b.marker == "zmin") floor = &b;
  ASSERT_NE(floor, nullptr);
  std::vector<Vec3> points;
  for (mesh::Index v : floor->vertices) points.push_back(g.grid.mesh.point(v));
  const structure::ModeShapes shapes = io::read_modes_csv(c.structure->modes_file, 4);
  const structure::SurfaceModes phi(shapes, points);
  const double p_inf = flow->freestream_pressure_pa();
  std::vector<double> expected(4, 0.0), scale(4, 0.0);
  double p_min = 1e300, p_max = -1e300;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double p = flow->solver().primitive()[static_cast<std::size_t>(floor->vertices[k])][4];
    p_min = std::min(p_min, p);
    p_max = std::max(p_max, p);
    const Vec3 f = (p - p_inf) * floor->area[k];
    for (int j = 0; j < 4; ++j) {
      expected[static_cast<std::size_t>(j)] += dot(f, phi.shape(static_cast<int>(k), j));
      scale[static_cast<std::size_t>(j)] += std::abs(dot(f, phi.shape(static_cast<int>(k), j)));
    }
  }
  ASSERT_GT(p_max - p_min, 1e-3 * p_inf) << "the steady flow should load the floor unevenly";
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_NEAR(q[j], expected[j], 1e-12 * scale[j]) << "mode " << j + 1;
    EXPECT_GT(std::abs(q[j]), 1e-6 * scale[j]) << "mode " << j + 1;
  }
}

}  // namespace
