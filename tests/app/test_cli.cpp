// End-to-end tests of the `mtsflow` command line: exit codes, messages, and the files a run
// leaves for ParaView, read back with VTK's own readers.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"
#include "engine/mesh/box_mesh.hpp"
#include "io/gmsh/gmsh_write.hpp"
#include "io/hdf5/history.hpp"

namespace {

namespace fs = std::filesystem;
using mtsflow::test::mtsflow;
using mtsflow::test::Result;
using mtsflow::test::scratch;

// The value of XML attribute `name` of the element starting at `at`.
std::string attribute(const std::string& xml, std::size_t at, const std::string& name) {
  const std::size_t begin = xml.find(name + "=\"", at) + name.size() + 2;
  return xml.substr(begin, xml.find('"', begin) - begin);
}

fs::path write_case(const fs::path& folder, const std::string& body) {
  const fs::path f = folder / "case.toml";
  std::ofstream(f) << body;
  return f;
}

const std::string small_case = R"([case]
name = "cli-test"
[time]
step_s = 0.1
steps = 4
[output]
write_every_steps = 2
[[grid]]
name = "box"
[grid.mesh]
source = "structured_box"
element = "mixed"
min_m = [0.0, 0.0, 0.0]
max_m = [1.0, 1.0, 1.0]
cells = [3, 3, 2]
[grid.motion]
kind = "rigid"
velocity_m_per_s = [0.0, 0.0, -1.0]
centre_m = [0.5, 0.5, 0.5]
)";

TEST(Cli, HelpExplainsEverySubcommandWithExamples) {
  const Result r = mtsflow("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* word :
       {"mesh", "run", "info", "--threads", "--output", "--log-level", "--version", "Example"})
    EXPECT_NE(r.output.find(word), std::string::npos) << word << "\n" << r.output;
  EXPECT_EQ(mtsflow("--version").code, 0);
}

TEST(Cli, BadArgumentsAndMissingFilesExitWithOne) {
  EXPECT_EQ(mtsflow("").code, 1);
  EXPECT_EQ(mtsflow("frobnicate").code, 1);
  const Result r = mtsflow("run /nonexistent/case.toml");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("/nonexistent/case.toml"), std::string::npos) << r.output;
  EXPECT_EQ(mtsflow("--threads 0 run x.toml").code, 1);
}

TEST(Cli, BadCaseFileNamesFileLineAndKey) {
  const fs::path dir = scratch("bad_case");
  std::string body = small_case;
  body.replace(body.find("step_s"), 6, "stpe_s");
  const fs::path f = write_case(dir, body);
  const Result r = mtsflow("run " + f.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(f.string() + ":4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("step_s"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "output" / "history.h5"));  // rejected before any work
}

TEST(Cli, RunWritesASeriesParaViewOpensWithItsTimes) {
  const fs::path dir = scratch("run");
  const fs::path f = write_case(dir, small_case);
  const fs::path out = dir / "results";
  const Result r = mtsflow("--threads 2 --output " + out.string() + " run " + f.string());
  ASSERT_EQ(r.code, 0) << r.output;

  // The .pvd lists steps 0, 2, 4 at t = 0, 0.2, 0.4 s.
  std::ifstream pvd(out / "solution.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), {});
  std::vector<double> times;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    times.push_back(std::stod(attribute(text, at, "timestep")));
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName((out / attribute(text, at, "file")).c_str());
    reader->Update();
    vtkUnstructuredGrid* grid = reader->GetOutput();
    ASSERT_GT(grid->GetNumberOfCells(), 0);
    vtkDataArray* w = grid->GetPointData()->GetArray("grid_velocity");
    ASSERT_NE(w, nullptr);
    EXPECT_DOUBLE_EQ(w->GetComponent(0, 2), -1.0);
  }
  ASSERT_EQ(times.size(), 3u) << text;
  EXPECT_DOUBLE_EQ(times[0], 0.0);
  EXPECT_DOUBLE_EQ(times[1], 0.2);
  EXPECT_DOUBLE_EQ(times[2], 0.4);

  // The history holds one row per step: the box falls at 1 m/s and keeps its volume.
  const mtsflow::io::HistoryData h = mtsflow::io::read_history((out / "history.h5").string());
  ASSERT_EQ(h.rows(), 5u);
  const auto& z = h.column("box.centroid_z");
  const auto& v = h.column("box.dual_volume");
  for (std::size_t k = 0; k < h.rows(); ++k) {
    EXPECT_NEAR(z[k] - z[0], -h.time_s[k], 1e-12);
    EXPECT_NEAR(v[k], 1.0, 1e-12);
  }
  EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
  EXPECT_TRUE(fs::exists(out / "history.csv"));
  EXPECT_TRUE(fs::exists(out / "step_graph.dot"));
}

TEST(Cli, MeshWritesGridsAndTable) {
  const fs::path dir = scratch("mesh");
  const fs::path f = write_case(dir, small_case);
  const Result r = mtsflow("mesh " + f.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("vertices"), std::string::npos);
  EXPECT_NE(r.output.find("pyramids"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "output" / "mesh.pvd"));
  EXPECT_TRUE(fs::exists(dir / "output" / "mesh" / "box.vtu"));
  EXPECT_TRUE(fs::exists(dir / "output" / "mesh" / "box_zmin.vtp"));

  // `info` on the written Gmsh mesh prints its element counts, markers and quality.
  const Result info = mtsflow("info " + (dir / "output" / "mesh" / "box.msh").string());
  ASSERT_EQ(info.code, 0) << info.output;
  for (const char* word : {"tets", "pyramids", "prisms", "hexes", "zmin", "xmax", "skewness",
                           "aspect ratio", "inverted 0", "colours"})
    EXPECT_NE(info.output.find(word), std::string::npos) << word << "\n" << info.output;
}

TEST(Cli, InfoOnATruncatedMeshExitsWithOneNamingTheFile) {
  const fs::path dir = scratch("truncated");
  const fs::path f = write_case(dir, small_case);
  ASSERT_EQ(mtsflow("mesh " + f.string()).code, 0);
  const fs::path msh = dir / "output" / "mesh" / "box.msh";
  const auto size = fs::file_size(msh);
  fs::resize_file(msh, size / 2);
  const Result r = mtsflow("info " + msh.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find(msh.string()), std::string::npos) << r.output;
}

TEST(Cli, InvertedElementsAreRejectedWithTheirIds) {
  const fs::path dir = scratch("inverted");
  mtsflow::mesh::BoxSpec s;
  s.cells = {5, 1, 1};
  s.pattern = mtsflow::mesh::BoxPattern::hex;
  mtsflow::mesh::Mesh m = mtsflow::mesh::make_box_mesh(s);
  // Fold hex 3 inside out. RCM would move it; the message names its index in the file.
  for (mtsflow::mesh::Index v = 0; v < m.point_count(); ++v)
    if (std::abs(m.point(v).x - 0.6) < 1e-12) m.point(v).x = 0.85;  // cell 3: [0.85, 0.8]
  const fs::path msh = dir / "folded.msh";
  mtsflow::io::write_mesh_msh(msh, m);
  const Result r = mtsflow("info " + msh.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("folded.msh"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("inverted element"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("in the input's cell order): 3"), std::string::npos) << r.output;
}

TEST(Cli, WingReleasedInVacuumKeepsItsEnergyAndWritesItsSurface) {
  const fs::path dir = scratch("wing");
  const fs::path modes =
      fs::path(MTSFLOW_SOURCE_DIR) / "data" / "agard445" / "modes_121node_dz.csv";
  const fs::path f = write_case(dir, R"([case]
name = "wing"
[time]
step_s = 1.0e-4
steps = 300
[output]
write_every_steps = 100
[structure]
modes_file = ")" + modes.string() + R"("
generalized_stiffness = [3637.72115, 57501.1281, 92275.89, 330845.6]
release_load_n = [0.0, 0.0, -40.442]
attachment_point_m = [0.636425, 0.381, 0.0]
)");
  const Result r = mtsflow("run " + f.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto h = mtsflow::io::read_history((dir / "output" / "history.h5").string());
  ASSERT_EQ(h.rows(), 301u);
  const auto& energy = h.column("wing.energy");
  // Undamped, unforced: the trapezoidal rule conserves the modal energy to round-off.
  for (double e : energy) EXPECT_NEAR(e, energy.front(), 1e-12 * energy.front());
  EXPECT_GT(energy.front(), 0.0);
  // Released from the weight's static deflection: the tip starts below the plane, at rest.
  EXPECT_LT(h.column("wing.tip_te_dz").front(), -5e-3);
  EXPECT_EQ(h.column("wing.xidot_1").front(), 0.0);
  std::ifstream pvd(dir / "output" / "wing.pvd");
  const std::string text((std::istreambuf_iterator<char>(pvd)), {});
  std::vector<double> times;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1))
    times.push_back(std::stod(attribute(text, at, "timestep")));
  ASSERT_EQ(times.size(), 4u) << text;  // steps 0, 100, 200, 300
  for (std::size_t k = 0; k < times.size(); ++k)
    EXPECT_NEAR(times[k], 0.01 * static_cast<double>(k), 1e-15);
}

TEST(Cli, StoreFallsFreelyUnderGravity) {
  const fs::path dir = scratch("store");
  const fs::path f = write_case(dir, R"([case]
name = "store"
[time]
step_s = 0.01
steps = 50
[rigid]
position_m = [0.5, 0.381, -0.12]
euler_angles_deg = [10.0, -5.0, 3.0]
)");
  const Result r = mtsflow("run " + f.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto h = mtsflow::io::read_history((dir / "output" / "history.h5").string());
  ASSERT_EQ(h.rows(), 51u);
  for (std::size_t k = 0; k < h.rows(); ++k) {
    const double t = h.time_s[k];
    EXPECT_NEAR(h.column("store.z")[k], -0.12 - 0.5 * 9.80665 * t * t, 1e-12);
    EXPECT_NEAR(h.column("store.x")[k], 0.5, 1e-12);
    EXPECT_NEAR(h.column("store.roll")[k], 10.0, 1e-9);
  }
}

// The store's surface moves rigidly with the 6-DOF body: distances between its points are kept
// and its points follow the centre of mass.
TEST(Cli, StoreSurfaceMovesWithTheBody) {
  MTSFLOW_SKIP_GMSH_UNDER_ASAN();
  const fs::path dir = scratch("store_surface");
  const fs::path section =
      fs::path(MTSFLOW_SOURCE_DIR) / "data" / "agard445" / "naca65a004_half_thickness.csv";
  const fs::path f = write_case(dir, R"([case]
name = "store"
[time]
step_s = 0.001
steps = 200
[output]
write_every_steps = 200
[geometry]
section_file = ")" + section.string() + R"("
[rigid]
position_m = [0.5, 0.381, -0.1]
inertia_kg_m2 = [0.009, 0.122, 0.126, 0.0, 0.0, 0.0]
angular_velocity_rad_per_s = [3.0, 0.0, 0.0]
write_surface = true
)");
  const Result r = mtsflow("run " + f.string());
  ASSERT_EQ(r.code, 0) << r.output;
  auto read = [](const fs::path& file) {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> p = reader->GetOutput();
    return p;
  };
  const auto first = read(dir / "output" / "store" / "store_000000.vtp");
  const auto last = read(dir / "output" / "store" / "store_000200.vtp");
  ASSERT_GT(first->GetNumberOfPoints(), 100);
  ASSERT_EQ(first->GetNumberOfPoints(), last->GetNumberOfPoints());
  const auto h = mtsflow::io::read_history((dir / "output" / "history.h5").string());
  const double dz = h.column("store.z").back() - h.column("store.z").front();
  // Translation is integrated in the spinning body axes: a second-order error, 4e-7 m here.
  EXPECT_NEAR(dz, -0.5 * 9.80665 * 0.2 * 0.2, 1e-6);
  const vtkIdType n = first->GetNumberOfPoints();
  for (vtkIdType a = 0; a < n; a += n / 7) {
    double p0[3], p1[3], q0[3], q1[3];
    first->GetPoint(a, p0);
    first->GetPoint((a + n / 2) % n, p1);
    last->GetPoint(a, q0);
    last->GetPoint((a + n / 2) % n, q1);
    const double d0 = std::hypot(p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
    const double d1 = std::hypot(q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2]);
    EXPECT_NEAR(d1, d0, 1e-12);
    // Rolling about the principal body axis x (through the centre of mass) keeps every x.
    EXPECT_NEAR(q0[0], p0[0], 1e-9);
  }
}

TEST(Cli, BadInertiaNamesTheKey) {
  const fs::path dir = scratch("inertia");
  const fs::path f = write_case(dir, R"([case]
name = "store"
[time]
step_s = 0.01
steps = 5
[rigid]
inertia_kg_m2 = [0.009, 0.122, 0.126, 0.0, 0.0, 0.5]
)");
  const Result r = mtsflow("run " + f.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("rigid.inertia_kg_m2"), std::string::npos) << r.output;
}

TEST(Cli, MeshesAReferenceGridAtTheLevelGivenAndCachesIt) {
  MTSFLOW_SKIP_GMSH_UNDER_ASAN();
  const fs::path dir = scratch("reference");
  const fs::path section =
      fs::path(MTSFLOW_SOURCE_DIR) / "data" / "agard445" / "naca65a004_half_thickness.csv";
  const fs::path f = write_case(dir, R"([case]
name = "wing"
[time]
step_s = 0.01
steps = 1
[geometry]
section_file = ")" + section.string() + R"("
[[grid]]
name = "wing"
[grid.mesh]
source = "reference"
reference_grid = "wing_alone"
level = "fine"
)");
  const Result first = mtsflow("mesh --level coarse " + f.string());
  ASSERT_EQ(first.code, 0) << first.output;
  EXPECT_NE(first.output.find("level coarse, generated"), std::string::npos) << first.output;
  for (const char* marker : {"wing", "symmetry", "farfield"})
    EXPECT_TRUE(fs::exists(dir / "output" / "mesh" / (std::string("wing_") + marker + ".vtp")));
  EXPECT_TRUE(fs::exists(dir / "output" / "mesh" / "attachment.csv"));
  const Result second = mtsflow("mesh --level coarse " + f.string());
  ASSERT_EQ(second.code, 0) << second.output;
  EXPECT_NE(second.output.find("level coarse, from the cache"), std::string::npos) << second.output;
  EXPECT_EQ(mtsflow("mesh --level huge " + f.string()).code, 1);
}

TEST(Cli, RunThatCannotWriteExitsWithTwo) {
  const fs::path dir = scratch("unwritable");
  const fs::path f = write_case(dir, small_case);
  std::ofstream(dir / "blocker") << "a file where the output folder should be";
  const Result r = mtsflow("--output " + (dir / "blocker").string() + " run " + f.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("blocker"), std::string::npos) << r.output;
}

}  // namespace
