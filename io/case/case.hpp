#pragma once
// A case file (TOML) read into typed values: the case's name, time stepping, output and its
// component grids (how each mesh is made and how it moves). The format is described in
// docs/case-format.md, generated from the schema in case_schema.cpp.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/vec3.hpp"
#include "engine/flow/flow_geometry.hpp"  // BoundaryKind
#include "engine/flow/flow_solver.hpp"    // FlowModel, ImplicitScheme, TimeScheme
#include "engine/flow/flux_scheme.hpp"
#include "engine/flow/gradient.hpp"       // GradientMethod
#include "engine/flow/limiter_field.hpp"  // LimiterKind
#include "engine/flow/transport.hpp"      // ViscosityLaw
#include "engine/mesh/box_mesh.hpp"
#include "engine/mesh/domain.hpp"
#include "io/gmsh/gmsh_generate.hpp"  // the quasi-2-D grids' parameter structs (no Gmsh types)

namespace mtsflow::io {

enum class MeshSource {
  file,
  structured_box,
  gmsh_box,
  gmsh_sphere_shell,
  gmsh_flat_plate,
  gmsh_airfoil,
  reference
};

/// How a component grid's mesh is made; only the members of the chosen source are meaningful.
struct MeshSpec {
  MeshSource source = MeshSource::structured_box;
  std::filesystem::path file;  ///< file: resolved against the case file's folder
  mesh::BoxPattern element = mesh::BoxPattern::tet;  ///< structured_box
  Vec3 min_m{0.0, 0.0, 0.0};                         ///< structured_box, gmsh_box
  Vec3 max_m{1.0, 1.0, 1.0};                         ///< structured_box, gmsh_box
  std::array<int, 3> cells{4, 4, 4};                 ///< structured_box
  double perturbation = 0.0;                         ///< structured_box
  double size_m = 0.1;                               ///< gmsh kinds: target element size
  Vec3 centre_m{0.0, 0.0, 0.0};                      ///< gmsh_sphere_shell
  double radius_inner_m = 0.5;                       ///< gmsh_sphere_shell
  double radius_outer_m = 1.0;                       ///< gmsh_sphere_shell
  double size_wall_m = 0.0;                          ///< gmsh_sphere_shell: size on the sphere
  std::string reference_grid =
      "background";              ///< reference: background, store, wing_alone, store_alone
  std::string level = "coarse";  ///< reference: coarse, medium, fine
  GmshFlatPlateSpec flat_plate;  ///< gmsh_flat_plate (its defaults are the case file's)
  GmshAirfoilSpec airfoil;       ///< gmsh_airfoil (likewise)
};

struct GridSpec {
  std::string name;
  MeshSpec mesh;
  mesh::MotionKind motion = mesh::MotionKind::fixed;
  mesh::RigidMotion rigid;    ///< zero unless motion = rigid
  mesh::PitchMotion pitch;    ///< unless motion = pitch: zero amplitude
  mesh::DeformMotion deform;  ///< unless motion = deform: zero amplitude
};

/// [structure]: the carrier wing's modal model and its release from a static load.
struct StructureSpec {
  std::filesystem::path modes_file;  ///< resolved against the case folder
  int mode_count = 4;
  std::vector<double> generalized_stiffness;  ///< 1/s^2, one per mode (at least mode_count)
  double damping_ratio = 0.0;
  Vec3 release_load_n;
  Vec3 attachment_point_m;
  std::vector<double> initial_modal_velocity;  ///< xi_dot(0) per mode (missing: 0)
  bool hold = false;                           ///< with a flow: held at its initial state
  std::string wall_marker = "wing";            ///< with a flow: the wall it carries
  double deformation_radius_m = 1.0;           ///< with a flow: the volume deformation's fade
};

/// [rigid]: a 6-DOF body in free flight under gravity.
struct RigidSpec {
  double mass_kg = 4.124;
  std::array<double, 6> inertia_kg_m2{0.009, 0.122, 0.126,
                                      0.0,   0.0,   0.002};  ///< Ix Iy Iz Ixy Iyz Ixz
  bool quaternion = true;
  Vec3 position_m;  ///< CFD axes
  Vec3 velocity_m_per_s;
  Vec3 angular_velocity_rad_per_s;
  Vec3 euler_angles_deg;
  double gravity_m_per_s2 = 9.80665;
  bool write_surface = false;         ///< write the reference store's surface moving with the body
  std::string wall_marker = "store";  ///< with a flow: the body's wall marker
};

/// [geometry]: parameters of the reference case's geometry (docs/geometry.md).
struct GeometrySpec {
  std::filesystem::path section_file;  ///< resolved against the case folder
  Vec3 store_nose_m{0.20, 0.381, -0.10};
  /// Prism layers on the walls of the reference grids (docs/geometry.md): the first height for
  /// boundary_layer_y_plus at the flow's Reynolds number, layers growing by
  /// boundary_layer_growth.
  bool boundary_layer = false;
  double boundary_layer_y_plus = 1.0;
  double boundary_layer_growth = 1.2;
};

/// [flow] mode: a steady solve, or unsteady flow by dual time stepping over the case's steps.
enum class FlowMode { steady, unsteady };

/// [flow] initial: the state an unsteady run starts from, the free stream or the steady flow.
enum class InitialState { freestream, steady };

/// [flow]: the flow solver's free stream, numerics and boundary conditions. The options picked by
/// name in the case file are read into typed values (the names: case_schema.hpp, engine/flow).
struct FlowSpec {
  double mach = 0.5, angle_of_attack_deg = 0.0, sideslip_deg = 0.0;
  double pressure_pa = 101325.0, temperature_K = 288.15;
  /// When positive, the free-stream pressure follows from Re = rho V L / mu(T) (pressure_pa is
  /// then not given).
  double reynolds_number = 0.0, reynolds_length_m = 1.0;
  flow::FlowModel model = flow::FlowModel::euler;
  flow::ViscosityLaw viscosity_law = flow::ViscosityLaw::sutherland;
  double viscosity_pa_s = 1.716e-5;  ///< constant law: mu; Sutherland: mu_ref at 273.15 K
  double prandtl = 0.72;
  double prandtl_turbulent = 0.9;       ///< turbulent models
  int turbulence_sweeps = 1;            ///< turbulent models: sweeps per equation and iteration
  double turbulence_intensity = 0.001;  ///< SST: free-stream I (a fraction)
  double eddy_viscosity_ratio = 0.01;   ///< SST: free-stream mu_t / mu
  flow::FluxScheme flux = flow::FluxScheme::roe;
  flow::GradientMethod gradient;  ///< least squares with 1 / |d|^2 weights
  flow::LimiterKind limiter = flow::LimiterKind::venkatakrishnan;
  flow::ImplicitScheme implicit = flow::ImplicitScheme::lusgs;
  bool strong_symmetry = false;   ///< symmetry = "strong" (else "weak")
  bool strong_slip_wall = false;  ///< slip_wall = "strong" (else "weak")
  bool quasi_2d = false;
  FlowMode mode = FlowMode::steady;
  flow::TimeScheme time_scheme = flow::TimeScheme::bdf2;  ///< unsteady: bdf1 or bdf2
  int inner_iterations = 50;
  double inner_orders = 3.0;
  int sgs_sweeps = 1;
  bool line_interior = false;
  bool second_order = true;
  double muscl_kappa = 0.0;
  std::int64_t first_order_iterations = 0;
  bool roe_low_mach_fix = false;
  double venkat_range_fraction = 1e-3;
  double venkat_k = 5.0, cfl = 50.0, cfl_start = 5.0, lusgs_omega = 1.5;
  std::int64_t cfl_ramp_iterations = 50, max_iterations = 2000;
  double residual_orders = 8.0;
  double limiter_freeze_orders = 0.0;  ///< freeze the limiter after this drop; 0: never
  /// Unsteady: the initial state, the free stream or the steady flow (a steady solve on the grid
  /// at t = 0 of up to initial_iterations, until the residual has dropped initial_orders).
  InitialState initial = InitialState::freestream;
  std::int64_t initial_iterations = 2000;
  double initial_orders = 6.0;
  double reference_area_m2 = 1.0, reference_length_m = 1.0;
  Vec3 moment_centre_m;
  struct Boundary {
    std::string marker;
    flow::BoundaryKind kind = flow::BoundaryKind::farfield;
    double pressure_pa = 0.0;  ///< pressure_outlet: its static pressure; 0: the free stream's
  };
  std::vector<Boundary> boundary;
};

/// [rom]: the ARX reduced-order model (docs/theory/rom.md); read by `mtsflow rom`.
struct RomSpec {
  double time_step_s = 1e-4;
  double mach = 0.0;
  double angle_of_attack_deg = 0.0;
  double dynamic_pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
  std::filesystem::path rom_file;  ///< resolved against the output folder by the command line
  struct Signal {
    double max_frequency_hz = 200.0;
    double amplitude = 1e-3;
    std::vector<double> amplitude_ratios{1.0, 0.1, 0.01, 0.001};
    double gap_units = 7.0;
    double lead_units = 1.0;
    std::int64_t verifying_steps = 3000;
    double verifying_amplitude_fraction = 0.5;
  } signal;
  struct Training {
    std::filesystem::path training_samples;   ///< resolved against the case folder; empty: default
    std::filesystem::path verifying_samples;  ///< as above
    int na_max = 4, nb_max = 4;
    double tikhonov = 0.0;
    bool static_term = true;
  } training;
  struct Flutter {
    double q_min_pa = 0.0, q_max_pa = 2e4;
    int scan_points = 200;
    double semi_chord_m = 0.2794;
    int torsion_mode = 2;     ///< 1-based
    double mass_ratio = 0.0;  ///< 0: no speed index
  } flutter;
  struct ReferenceModel {
    std::vector<double> lag_rates_per_s, steady_gain, lag_gain, static_force;
  };
  std::optional<ReferenceModel> reference_model;

  int mode_count() const { return static_cast<int>(signal.amplitude_ratios.size()); }
};

struct Case {
  std::filesystem::path file;    ///< the case file, as given
  std::filesystem::path folder;  ///< absolute folder of the case file
  std::string name;
  std::string description;
  double step_s = 0.01;
  std::int64_t steps = 1;
  std::filesystem::path output_directory;  ///< resolved against folder
  std::int64_t write_every_steps = 1;
  std::int64_t checkpoint_every_steps = 0;  ///< 0: only at the end
  std::vector<GridSpec> grids;
  GeometrySpec geometry;
  std::optional<StructureSpec> structure;
  std::optional<RigidSpec> rigid;
  std::optional<RomSpec> rom;
  std::optional<FlowSpec> flow;
};

/// Reads and checks a case file; throws InputError listing every problem found.
Case load_case(const std::filesystem::path& file);
/// As load_case for text already in memory; `file_for_messages` names it in messages and its
/// folder is the one relative paths are resolved against.
Case parse_case(std::string_view toml_text, const std::filesystem::path& file_for_messages);

std::string_view to_string(MeshSource source);
/// The case-file name of a motion kind ("fixed", "rigid", "pitch", "deform").
std::string_view to_string(mesh::MotionKind kind);
/// The case-file names of [flow]'s mode ("steady", "unsteady"), time scheme ("bdf1", "bdf2") and
/// initial state ("freestream", "steady").
std::string_view to_string(FlowMode mode);
std::string_view to_string(flow::TimeScheme scheme);
std::string_view to_string(InitialState state);

}  // namespace mtsflow::io
