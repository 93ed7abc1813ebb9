// The case file schema: adding a key is one line here (plus reading it in case.cpp).
#include "io/case/case_schema.hpp"

#include <vector>

#include "io/gmsh/gmsh_grading.hpp"  // max_growth_ratio

namespace mtsflow::io {

namespace {

template <class E, std::size_t N>
std::vector<std::string> names(const std::array<NamedValue<E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& [name, value] : table) out.emplace_back(name);
  return out;
}

/// The case-file names of an engine enumeration: name_of of each of `all`, in its order.
template <class Range, class NameOf>
std::vector<std::string> names(const Range& all, NameOf name_of) {
  std::vector<std::string> out;
  for (const auto value : all) out.emplace_back(name_of(value));
  return out;
}

/// [[flow.boundary]] kind: every flow::BoundaryKind but interface, which no case file sets.
std::vector<std::string> boundary_kind_names() {
  std::vector<std::string> out;
  for (const flow::BoundaryKind kind : flow::all_boundary_kinds)
    if (kind != flow::BoundaryKind::interface) out.emplace_back(flow::boundary_kind_name(kind));
  return out;
}

schema::Key make_case_schema() {
  using namespace schema;
  const std::vector<std::string> box{"structured_box", "gmsh_box"};
  const std::vector<std::string> gmsh{"gmsh_box", "gmsh_sphere_shell"};
  const std::vector<std::string> sphere{"gmsh_sphere_shell"};
  const std::vector<std::string> plate_only{"gmsh_flat_plate"};
  const std::vector<std::string> airfoil_only{"gmsh_airfoil"};
  const std::vector<std::string> quasi_2d{"gmsh_flat_plate", "gmsh_airfoil"};
  const GmshFlatPlateSpec plate;  // the generators' defaults are the case file's
  const GmshAirfoilSpec airfoil;
  const auto count = [](int n) { return std::int64_t{n}; };
  const auto both = [&](double plate_value, double airfoil_value) {
    if (plate_value == airfoil_value) return " Default: " + format_number(plate_value) + ".";
    return " Default: " + format_number(plate_value) + " (gmsh_flat_plate), " +
           format_number(airfoil_value) + " (gmsh_airfoil).";
  };
  const std::vector<std::string> rigid{"rigid"};
  const std::vector<double> zero{0.0, 0.0, 0.0};
  // clang-format off
  return table("", "", {
    table("case", "What the case is.", {
      string("name", "Short name of the case, used in output file names.").not_empty().required(),
      string("description", "Free text describing the case.").default_to(""),
    }).required(),
    table("time", "Physical time stepping.", {
      floating("step_s", "s", "Physical time step.").above(0.0).required(),
      integer("steps", "", "Number of physical time steps.").at_least(1).required(),
    }).required(),
    table("output", "Where and how often results are written.", {
      string("directory", "Output folder, relative to the case file's folder; the command "
             "line's --output overrides it.").default_to("output"),
      integer("write_every_steps", "", "VTK output interval in physical steps.")
          .at_least(1).default_to(std::int64_t{1}),
      integer("checkpoint_every_steps", "", "Checkpoint interval in physical steps; 0 writes "
              "one only at the end.").at_least(0).default_to(std::int64_t{0}),
    }),
    table_array("grid", "Component grids (a background grid, near-body grids), each with its "
                "own mesh and motion; names are unique.", {
      string("name", "Unique name of the grid.").not_empty().required(),
      table("mesh", "How the grid's mesh is made; which keys apply depends on `source`.", {
        one_of("source", names(mesh_source_names), "Where the mesh comes from.").required(),
        string("file", "Mesh file, relative to the case file's folder.")
            .not_empty().required().when("source", {"file"}),
        one_of("element", names(box_pattern_names), "Elements filling each block of the box.")
            .default_to("tet").when("source", {"structured_box"}),
        float_array("min_m", 3, "m", "Lower corner of the box.").required().when("source", box),
        float_array("max_m", 3, "m", "Upper corner of the box (> min_m in every component).")
            .required().when("source", box),
        integer_array("cells", 3, "", "Blocks in x, y and z.")
            .in_range(1, 1e6).required().when("source", {"structured_box"}),
        floating("perturbation", "", "Random displacement of interior vertices as a fraction "
                 "of the block size (deterministic).")
            .in_range(0.0, 0.3).default_to(0.0).when("source", {"structured_box"}),
        floating("size_m", "m", "Target element size.").above(0.0).required().when("source", gmsh),
        float_array("centre_m", 3, "m", "Centre of the spheres.").required().when("source", sphere),
        floating("radius_inner_m", "m", "Radius of the inner sphere (the body surface).")
            .above(0.0).required().when("source", sphere),
        floating("radius_outer_m", "m", "Radius of the outer sphere (> radius_inner_m).")
            .above(0.0).required().when("source", sphere),
        floating("size_wall_m", "m", "Target element size on the inner sphere, growing linearly "
                 "to size_m at half the gap; 0: size_m everywhere.")
            .at_least(0.0).default_to(0.0).when("source", sphere),
        one_of("reference_grid", {"background", "store", "wing_alone", "store_alone"},
               "Which grid of the reference case ([geometry], docs/geometry.md).")
            .required().when("source", {"reference"}),
        one_of("level", {"coarse", "medium", "fine"}, "Mesh level (about 5e4, 3e5, 1.5e6 "
               "vertices for background + store); the command line's --level overrides it.")
            .default_to("coarse").when("source", {"reference"}),
        floating("span_m", "m", "Quasi-2-D grids (docs/grids-quasi-2d.md): thickness of the "
                 "one layer of prisms in z; both z planes are the marker \"sides\"." +
                 both(plate.span_m, airfoil.span_m)).above(0.0).when("source", quasi_2d),
        one_of("cell_type", {"prism", "hex"}, "Quasi-2-D grids: each quadrilateral of the planar "
               "grid split into two triangles and extruded into two prisms, or extruded whole into "
               "one hexahedron.").default_to("prism").when("source", quasi_2d),
        floating("first_cell_height_m", "m", "Quasi-2-D grids: wall-normal size of the first "
                 "cell on the plate (y = 0) or the airfoil, exact." +
                 both(plate.first_cell_height_m, airfoil.first_cell_height_m))
            .above(0.0).when("source", quasi_2d),
        floating("plate_length_m", "m", "Flat plate: the no-slip plate runs from the leading "
                 "edge x = 0 to x = plate_length_m (the outflow).").above(0.0)
            .default_to(plate.plate_length_m).when("source", plate_only),
        floating("upstream_m", "m", "Flat plate: length of the symmetry plane ahead of the "
                 "leading edge (the inflow is at x = -upstream_m).").above(0.0)
            .default_to(plate.upstream_m).when("source", plate_only),
        floating("height_m", "m", "Flat plate: height of the domain (the top is at y = "
                 "height_m).").above(0.0).default_to(plate.height_m).when("source", plate_only),
        integer("cells_x_plate", "", "Flat plate: cells along the plate.").in_range(2, 1e6)
            .default_to(count(plate.cells_x_plate)).when("source", plate_only),
        integer("cells_x_upstream", "", "Flat plate: cells ahead of the leading edge.")
            .in_range(2, 1e6).default_to(count(plate.cells_x_upstream))
            .when("source", plate_only),
        integer("cells_y", "", "Flat plate: cells from the plate to the top.").in_range(2, 1e6)
            .default_to(count(plate.cells_y)).when("source", plate_only),
        floating("first_cell_length_m", "m", "Flat plate: streamwise size of the first cells on "
                 "both sides of the leading edge.").above(0.0)
            .default_to(plate.first_cell_length_m).when("source", plate_only),
        floating("growth_x", "", "Flat plate: growth ratio of neighbouring cells away from the "
                 "leading edge, both ways (geometric, then uniform, or growing faster where the "
                 "cells would not fill the length; docs/grids-quasi-2d.md).")
            .in_range(1.0, max_growth_ratio)
            .default_to(plate.growth_x).when("source", plate_only),
        floating("growth_y", "", "Flat plate: growth ratio of neighbouring cells away from the "
                 "plate (as growth_x).").in_range(1.0, max_growth_ratio)
            .default_to(plate.growth_y).when("source", plate_only),
        floating("farfield_chords", "", "Airfoil: radius of the far field's half circle about "
                 "the trailing edge and distance of the outflow plane behind it, in chords "
                 "(1 m); the NASA TMR's grids use 500.").at_least(2.0)
            .default_to(airfoil.farfield_chords).when("source", airfoil_only),
        integer("cells_airfoil", "", "Airfoil: cells around the airfoil, both surfaces (even).")
            .in_range(8, 1e6).default_to(count(airfoil.cells_airfoil))
            .when("source", airfoil_only),
        integer("cells_wake", "", "Airfoil: cells along the wake cut, each side.")
            .in_range(2, 1e6).default_to(count(airfoil.cells_wake)).when("source", airfoil_only),
        integer("cells_normal", "", "Airfoil: cells from the airfoil or the wake cut to the far "
                "field.").in_range(4, 1e6).default_to(count(airfoil.cells_normal))
            .when("source", airfoil_only),
        floating("growth", "", "Airfoil: growth ratio of neighbouring cells away from the wall "
                 "and along the wake (as growth_x).").in_range(1.0, max_growth_ratio)
            .default_to(airfoil.growth).when("source", airfoil_only),
        floating("le_spacing_m", "m", "Airfoil: surface spacing at the leading edge.")
            .above(0.0).default_to(airfoil.le_spacing_m).when("source", airfoil_only),
        floating("te_spacing_m", "m", "Airfoil: surface spacing at the trailing edge, and the "
                 "first spacing along the wake.").above(0.0).default_to(airfoil.te_spacing_m)
            .when("source", airfoil_only),
      }).required(),
      table("motion", "Prescribed motion of the grid.", {
        one_of("kind", names(motion_kind_names), "How the grid moves.").default_to("fixed"),
        float_array("velocity_m_per_s", 3, "m/s", "Constant translation velocity.")
            .default_to(zero).when("kind", rigid),
        float_array("angular_velocity_rad_per_s", 3, "rad/s", "Constant angular velocity.")
            .default_to(zero).when("kind", rigid),
        float_array("centre_m", 3, "m", "Centre of rotation at t = 0; it moves with the grid "
                    "(rigid) or stays (pitch).")
            .default_to(zero).when("kind", {"rigid", "pitch"}),
        float_array("axis", 3, "", "Pitch axis (normalised; CFD axes, y: nose-up for positive "
                    "angles).").default_to(std::vector<double>{0.0, 1.0, 0.0})
            .when("kind", {"pitch"}),
        floating("amplitude_deg", "deg", "Pitch amplitude: theta(t) = amplitude sin(2 pi f t).")
            .in_range(0.0, 45.0).required().when("kind", {"pitch"}),
        floating("frequency_hz", "Hz", "Frequency f of the pitch or of the deformation.")
            .at_least(0.0).required().when("kind", {"pitch", "deform"}),
        float_array("box_min_m", 3, "m", "Deform: lower corner of the box whose points move "
                    "(docs/theory/flow-solver.md, \"Deforming grids\"); nothing moves outside.")
            .required().when("kind", {"deform"}),
        float_array("box_max_m", 3, "m", "Deform: upper corner of the box.").required()
            .when("kind", {"deform"}),
        floating("amplitude_m", "m", "Deform: amplitude a of x = x0 + a sin(2 pi f t) [phi(x0) e "
                 "+ b chi(x0)]; the map must stay one-to-one (checked).").at_least(0.0)
            .required().when("kind", {"deform"}),
        float_array("direction", 3, "", "Deform: direction e of the bulge phi(x0) e (not "
                    "normalised).").default_to(std::vector<double>{0.0, 0.0, 1.0})
            .when("kind", {"deform"}),
        floating("twist", "", "Deform: weight b of the twisting field chi(x0).").default_to(0.0)
            .when("kind", {"deform"}),
      }),
    }),
    table("geometry", "The reference case's geometry (AGARD 445.6 wing and delta-wing store, "
          "docs/geometry.md), used by grids with source = \"reference\".", {
      string("section_file", "Wing section half-thickness table (CSV), relative to the case "
             "file's folder.").default_to("../../data/agard445/naca65a004_half_thickness.csv"),
      float_array("store_nose_m", 3, "m", "The store's nose in CFD axes (x aft, y span, z up).")
          .default_to(std::vector<double>{0.20, 0.381, -0.10}),
      boolean("boundary_layer", "Prism layers on the walls of the reference grids, extruded "
              "from the wall mesh, tetrahedra outside (docs/geometry.md); the first height for "
              "`boundary_layer_y_plus` at the Reynolds number of [flow] (reynolds_number, scaled "
              "to the wing's root chord) or of the reference case (1.58e6), enough layers to "
              "hold the boundary layer.").default_to(false),
      floating("boundary_layer_y_plus", "", "Target y+ of the first cell (flat-plate "
               "estimate).").above(0.0).default_to(1.0),
      floating("boundary_layer_growth", "", "Height ratio of successive layers.")
          .in_range(1.0, 1.5).default_to(1.2),
    }),
    table("structure", "Modal structural dynamics of the carrier wing (paper section 2.3, "
          "docs/theory/structure.md). The run starts from the static deflection under "
          "`release_load_n` and the load vanishes at t = 0 (free vibration in vacuum).", {
      string("modes_file", "Modal deflection table (CSV: node, x_m, y_m, dz of each mode), "
             "relative to the case file's folder.").not_empty().required(),
      integer("mode_count", "", "Number of modes used (the reference uses 4).")
          .in_range(1, 64).default_to(std::int64_t{4}),
      float_array("generalized_stiffness", 0, "1/s^2", "Generalized stiffness K_ii = omega_i^2 "
                  "of each mode (mass-normalised shapes: M = I); at least mode_count values.")
          .above(0.0).required(),
      floating("damping_ratio", "", "Modal damping ratio of every mode, G = 2 zeta omega "
               "(0: undamped).").in_range(0.0, 1.0).default_to(0.0),
      float_array("release_load_n", 3, "N", "Concentrated load held at the attachment point "
                  "before release (CFD axes, z up).").default_to(zero),
      float_array("attachment_point_m", 3, "m", "Where the load acts (x, y on the wing plane).")
          .default_to(zero),
      float_array("initial_modal_velocity", 0, "m kg^0.5/s", "Initial rate of each modal "
                  "coordinate, xi_dot(0) (missing modes: 0)."),
      boolean("hold", "Held at its initial state: with a [flow], the generalized forces are "
              "computed and recorded but the structure does not move (a rigid wing).")
          .default_to(false),
      string("wall_marker", "With a [flow]: the wall marker of the flow's grid that the "
             "structure carries (loads in, modal displacements out).").default_to("wing"),
      floating("deformation_radius_m", "m", "With a [flow]: the provisional volume deformation "
               "fades the wall's modal displacement to zero over this distance from the wall.")
          .above(0.0).default_to(1.0),
    }),
    table("rigid", "6-DOF rigid body (paper section 2.4, docs/theory/rigid-body.md): free "
          "flight under gravity. Defaults: the store of the reference case.", {
      floating("mass_kg", "kg", "Mass.").above(0.0).default_to(4.124),
      float_array("inertia_kg_m2", 6, "kg m^2", "Ix, Iy, Iz, Ixy, Iyz, Ixz about the centre of "
                  "mass, body axes (x forward, y right, z down).")
          .default_to(std::vector<double>{0.009, 0.122, 0.126, 0.0, 0.0, 0.002}),
      one_of("attitude", {"euler", "quaternion"}, "Attitude parametrisation (Euler angles are "
             "singular at pitch +-90 deg).").default_to("quaternion"),
      float_array("position_m", 3, "m", "Initial centre of mass, CFD axes (x aft, y right "
                  "wing, z up).").default_to(zero),
      float_array("velocity_m_per_s", 3, "m/s", "Initial velocity (u, v, w), body axes.")
          .default_to(zero),
      float_array("angular_velocity_rad_per_s", 3, "rad/s", "Initial (p, q, r), body axes.")
          .default_to(zero),
      float_array("euler_angles_deg", 3, "deg", "Initial roll, pitch, yaw (earth axes x "
                  "forward, y right, z down).").default_to(zero),
      floating("gravity_m_per_s2", "m/s^2", "Gravitational acceleration.").at_least(0.0)
          .default_to(9.80665),
      boolean("write_surface", "Write the store's surface (the [geometry] store, coarse grid) "
              "moving with the body to store.pvd at every output step.").default_to(false),
      string("wall_marker", "With a [flow]: the wall marker of the flow's grid that is the "
             "body's surface (its pressure loads about the centre of mass drive the body; the "
             "whole grid moves with it; position_m is the centre of mass in that grid's "
             "coordinates).").default_to("store"),
    }),
    table("flow", "Compressible flow on the median dual: inviscid, laminar or RANS (paper "
          "section 2.2, docs/theory/flow-solver.md, viscous.md, turbulence.md). Steady: "
          "pseudo-time iterations with local time steps until the residual has dropped "
          "`residual_orders` or `max_iterations` are done. Unsteady: dual time stepping. The "
          "flow is solved on the case's first grid.", {
      one_of("mode", names(flow_mode_names), "Steady flow, or unsteady flow by dual time "
             "stepping over the case's [time] steps (the first grid moving with its motion).")
          .default_to("steady"),
      one_of("time_scheme", names(time_scheme_names), "Physical time scheme of unsteady flow.")
          .default_to("bdf2").when("mode", {"unsteady"}),
      integer("inner_iterations", "", "Pseudo-time iterations per physical step at most.")
          .at_least(1).default_to(std::int64_t{50}).when("mode", {"unsteady"}),
      floating("inner_orders", "", "Residual drop that ends a physical step's iterations.")
          .above(0.0).default_to(3.0).when("mode", {"unsteady"}),
      floating("mach", "", "Free-stream Mach number.").above(0.0).required(),
      floating("angle_of_attack_deg", "deg", "Angle of attack: the stream turns from +x "
               "towards +z.").in_range(-90.0, 90.0).default_to(0.0),
      floating("sideslip_deg", "deg", "Sideslip: the stream turns towards +y.")
          .in_range(-90.0, 90.0).default_to(0.0),
      floating("pressure_pa", "Pa", "Free-stream static pressure.").above(0.0)
          .default_to(101325.0),
      floating("temperature_K", "K", "Free-stream static temperature.").above(0.0)
          .default_to(288.15),
      floating("reynolds_number", "", "Free-stream Reynolds number rho V L / mu(T) on "
               "reynolds_length_m; when given, the pressure follows from it (p = rho R T) and "
               "pressure_pa must not be given.").above(0.0),
      floating("reynolds_length_m", "m", "Reference length of reynolds_number.").above(0.0)
          .default_to(1.0),
      one_of("model", names(flow::all_flow_models, flow::flow_model_name),
             "Equations: Euler, the laminar Navier-Stokes equations (docs/theory/viscous.md), or "
             "the Reynolds-averaged ones with the Spalart-Allmaras model, standard or its "
             "negative-nu~ variant, or Menter's SST-2003 model (docs/theory/turbulence.md; the "
             "wall distance is that of the no-slip walls).")
          .default_to("euler"),
      one_of("viscosity_law", names(flow::all_viscosity_laws, flow::viscosity_law_name),
             "Dynamic viscosity: Sutherland's law mu_ref (T / 273.15 K)^1.5 (273.15 K + 110.4 K) "
             "/ (T + 110.4 K), or constant.")
          .default_to("sutherland").when("model", {"laminar", "sa", "sa_neg", "sst"}),
      floating("viscosity_pa_s", "Pa s", "The constant viscosity, or Sutherland's mu_ref at "
               "273.15 K.").above(0.0).default_to(1.716e-5)
          .when("model", {"laminar", "sa", "sa_neg", "sst"}),
      floating("prandtl", "", "Laminar Prandtl number.").above(0.0).default_to(0.72)
          .when("model", {"laminar", "sa", "sa_neg", "sst"}),
      floating("prandtl_turbulent", "", "Turbulent Prandtl number.").above(0.0)
          .default_to(0.9).when("model", {"sa", "sa_neg", "sst"}),
      integer("turbulence_sweeps", "", "Implicit sweeps of each turbulence equation per "
              "iteration.").in_range(1, 20).default_to(std::int64_t{1})
          .when("model", {"sa", "sa_neg", "sst"}),
      floating("turbulence_intensity", "", "SST: free-stream turbulence intensity I, a "
               "fraction (0.001 = 0.1 %); k_inf = 1.5 (I V)^2.").above(0.0).default_to(0.001)
          .when("model", {"sst"}),
      floating("eddy_viscosity_ratio", "", "SST: free-stream eddy-viscosity ratio mu_t / mu; "
               "omega_inf = rho k_inf / (mu ratio).").above(0.0).default_to(0.01)
          .when("model", {"sst"}),
      one_of("flux", names(flow::all_flux_schemes, flow::flux_scheme_name),
             "Inviscid flux scheme.").default_to("roe"),
      boolean("roe_low_mach_fix", "Roe: Rieper's low-Mach fix (the acoustic waves' normal "
              "velocity jump scaled by min(1, local Mach number); docs/theory/flow-numerics.md)."
              ).default_to(false),
      boolean("second_order", "MUSCL reconstruction with limited gradients.").default_to(true),
      floating("muscl_kappa", "", "MUSCL: the face states blend the vertex gradient (0) and the "
               "edge's own difference (towards 1): w_i + phi ((1 - kappa) grad . dx / 2 + kappa "
               "(w_j - w_i) / 2) (docs/theory/flow-numerics.md).").in_range(0.0, 0.9)
          .default_to(0.0),
      integer("first_order_iterations", "", "Second order: the first this many iterations of a "
              "steady run (or of the initial steady solve of an unsteady one) are first order, "
              "for a robust start.").in_range(0, 1e9).default_to(std::int64_t{0}),
      one_of("gradient", names(flow::all_gradient_methods, flow::gradient_method_name),
             "Gradient method (least_squares: weights 1 / |d|^2 on the neighbour offsets d; "
             "unweighted_least_squares: equal weights; docs/theory/flow-numerics.md).")
          .default_to("least_squares"),
      one_of("limiter", names(flow::all_limiter_kinds, flow::limiter_kind_name),
             "Slope limiter.")
          .default_to("venkatakrishnan"),
      floating("venkat_k", "", "Venkatakrishnan's constant K (eps^2 = (K h)^3).").at_least(0.0)
          .default_to(5.0),
      floating("venkat_range_fraction", "", "Venkatakrishnan's guard f: eps^2 is at least "
               "(f R)^2, R the variable's range over the grid, so that variations far below "
               "it are not limited where (K h)^3 is negligible (docs/theory/flow-numerics.md)."
               ).at_least(0.0).default_to(1e-3),
      floating("cfl", "", "CFL number of the local time step after the ramp.").above(0.0)
          .default_to(50.0),
      floating("cfl_start", "", "CFL number of the first iteration.").above(0.0)
          .default_to(5.0),
      integer("cfl_ramp_iterations", "", "Iterations over which the CFL number grows "
              "geometrically from cfl_start to cfl.").at_least(0).default_to(std::int64_t{50}),
      one_of("implicit", names(flow::all_implicit_schemes, flow::implicit_scheme_name),
             "Pseudo-time solver: matrix-free LU-SGS, symmetric Gauss-Seidel with flux Jacobians, "
             "or its line-implicit form along the lines of strong coupling from the no-slip walls "
             "(docs/theory/flow-solver.md).")
          .default_to("lusgs"),
      one_of("symmetry", names(imposition_names), "Symmetry planes: the weak (flux) condition "
             "only, or also strongly, the normal momentum removed at their vertices after every "
             "update (needed by SGS at large CFL on quasi-2-D grids, docs/theory/flow-solver.md)."
             ).default_to("weak"),
      one_of("slip_wall", names(imposition_names), "Slip walls: the weak (pressure flux) "
             "condition only, or also strongly, the normal momentum relative to the wall removed "
             "at their vertices after every update (docs/theory/flow-solver.md).")
          .default_to("weak"),
      boolean("quasi_2d", "One layer of cells between two symmetry planes (symmetry = "
              "\"strong\"): each vertex and its partner across the span carry the mean of "
              "their residuals and states, so the planes stay equal (docs/theory/flow-solver.md)."
              ).default_to(false),
      integer("sgs_sweeps", "", "Symmetric sweeps of SGS or line SGS per iteration.").in_range(1, 20)
          .default_to(std::int64_t{1}).when("implicit", {"sgs", "line_sgs"}),
      boolean("line_interior", "Line SGS: lines also from the anisotropic vertices away from the "
              "no-slip walls (wakes, stretched far-field cells), grown both ways "
              "(docs/theory/flow-solver.md).").default_to(false).when("implicit", {"line_sgs"}),
      floating("lusgs_omega", "", "Factor omega on the spectral radius in the implicit "
               "operator (>= 1).").at_least(1.0).default_to(1.5),
      integer("max_iterations", "", "Iteration limit (steady).").at_least(1)
          .default_to(std::int64_t{2000}).when("mode", {"steady"}),
      floating("residual_orders", "", "Stop when the density residual has dropped this many "
               "orders of magnitude below its largest value so far (steady).").above(0.0).default_to(8.0)
          .when("mode", {"steady"}),
      floating("limiter_freeze_orders", "", "Freeze the limiter factors once the density "
               "residual has dropped this many orders (steady runs and the initial steady "
               "solve of an unsteady one; 0: never), so that the limiter's switching cannot "
               "stall the convergence.").at_least(0.0).default_to(0.0),
      one_of("initial", names(initial_state_names), "Initial state of an unsteady run: the free "
             "stream everywhere, or the steady flow on the grid at t = 0 (solved first, with "
             "cfl_start, cfl and cfl_ramp_iterations).").default_to("freestream")
          .when("mode", {"unsteady"}),
      integer("initial_iterations", "", "Iteration limit of the initial steady solve.")
          .at_least(1).default_to(std::int64_t{2000}).when("initial", {"steady"}),
      floating("initial_orders", "", "The initial steady solve stops when the density "
               "residual has dropped this many orders.").above(0.0).default_to(6.0)
          .when("initial", {"steady"}),
      floating("reference_area_m2", "m^2", "Reference area of the force coefficients.")
          .above(0.0).default_to(1.0),
      floating("reference_length_m", "m", "Reference length of the moment coefficients.")
          .above(0.0).default_to(1.0),
      float_array("moment_centre_m", 3, "m", "Moment reference point.").default_to(zero),
      table_array("boundary", "Boundary condition of each marker of the grid; every marker "
                  "must be listed.", {
        string("marker", "Marker name (a physical surface of the grid).").not_empty().required(),
        one_of("kind", boundary_kind_names(),
               "Characteristic far field; pressure outlet at a static pressure (`pressure_pa`, "
               "the free stream's by default; everything else from the interior: an outflow "
               "plane that a boundary layer or wake crosses); slip wall; adiabatic no-slip wall moving with its grid (viscous "
               "models; forces are integrated on both kinds of wall; the turbulence models' wall "
               "distance is to these); symmetry plane.")
            .required(),
        floating("pressure_pa", "Pa", "Static pressure of a pressure outlet (default: the free "
                 "stream's).").above(0.0).when("kind", {"pressure_outlet"}),
      }),
    }),
    table("rom", "ARX reduced-order model of the generalized aerodynamic forces (paper section "
          "2.5, docs/theory/rom.md), used by `mtsflow rom`: training signal, identification, "
          "flutter. The mode count is the length of `signal.amplitude_ratios` and must equal "
          "[structure].mode_count.", {
      floating("time_step_s", "s", "ROM step ts of the samples (the structure's sub-step).")
          .above(0.0).required(),
      floating("mach", "", "Mach number of the training flight condition.").at_least(0.0)
          .required(),
      floating("angle_of_attack_deg", "deg", "Angle of attack of the training condition.")
          .default_to(0.0),
      floating("dynamic_pressure_pa", "Pa", "Dynamic pressure q of the training condition; "
               "the ROM's forces scale with q / q_train.").above(0.0).required(),
      floating("density_kg_m3", "kg/m^3", "Air density of the training condition.").above(0.0)
          .required(),
      string("rom_file", "Where `rom train` writes the ROM, relative to the output folder.")
          .not_empty().default_to("rom/rom.h5"),
      table("signal", "The 3211 training signal and the free-vibration verifying signal.", {
        floating("max_frequency_hz", "Hz", "Upper end of the band the training signal covers "
                 "(unit pulse width 1 / (2 f)).").above(0.0).default_to(200.0),
        floating("amplitude", "kg^0.5", "Amplitude of the first mode's pulses.").above(0.0)
            .default_to(1e-3),
        float_array("amplitude_ratios", 0, "", "Amplitude of each mode relative to the first "
                    "(paper: 1 : 0.1 : 0.01 : 0.001); one per mode.").above(0.0)
            .at_least_count(1).default_to(std::vector<double>{1.0, 0.1, 0.01, 0.001}),
        floating("gap_units", "", "Quiet time after each mode's pulse train, in pulse units.")
            .at_least(0.0).default_to(7.0),
        floating("lead_units", "", "Rest before the first pulse, in pulse units.").at_least(0.0)
            .default_to(1.0),
        integer("verifying_steps", "", "Length of the free-vibration verifying signal in ROM "
                "steps.").at_least(2).default_to(std::int64_t{3000}),
        floating("verifying_amplitude_fraction", "", "Free-vibration amplitude of each mode as "
                 "a fraction of its training amplitude.").above(0.0).default_to(0.5),
      }),
      table("training", "Identification (Eq. 10) and order search.", {
        string("training_samples", "Training sample file (.h5 or .csv, docs/theory/rom.md), "
               "relative to the case folder; empty: the one `rom signal` writes with "
               "[rom.reference_model].").default_to(""),
        string("verifying_samples", "Verifying sample file, as above.").default_to(""),
        integer("na_max", "", "Largest output order na searched.").in_range(1, 32)
            .default_to(std::int64_t{4}),
        integer("nb_max", "", "Largest input order nb searched.").in_range(1, 32)
            .default_to(std::int64_t{4}),
        floating("tikhonov", "", "Tikhonov regularisation on the column-scaled coefficients.")
            .at_least(0.0).default_to(0.0),
        boolean("static_term", "Identify the static force f_a0.").default_to(true),
      }),
      table("flutter", "Flutter analysis of structure + ROM versus dynamic pressure.", {
        floating("q_min_pa", "Pa", "Lower end of the dynamic-pressure scan.").at_least(0.0)
            .default_to(0.0),
        floating("q_max_pa", "Pa", "Upper end of the scan (> q_min_pa).").above(0.0)
            .default_to(2e4),
        integer("scan_points", "", "Points of the uniform scan.").in_range(2, 100000)
            .default_to(std::int64_t{200}),
        floating("semi_chord_m", "m", "Reference semi-chord b_s of the flutter speed index "
                 "(AGARD 445.6: root semi-chord 0.2794 m).").above(0.0).default_to(0.2794),
        integer("torsion_mode", "", "Mode whose frequency is omega_alpha (AGARD 445.6: the "
                "first torsion, mode 2).").at_least(1).default_to(std::int64_t{2}),
        floating("mass_ratio", "", "Mass ratio mu of the flutter speed index V / (b_s omega_alpha "
                 "sqrt(mu)) at the training density (Yates' tables give it per test point); 0: "
                 "the index is not reported.").at_least(0.0).default_to(0.0),
      }),
      table("reference_model", "A known linear aerodynamic model that stands in for CFD "
            "(docs/theory/rom.md): x' = -beta x + xi, f_a = q (A_0 xi + A_1 x) + f_a0. With it, "
            "`rom signal` also writes the forces of both signals.", {
        float_array("lag_rates_per_s", 0, "1/s", "Lag rates beta, one per mode.").above(0.0)
            .required(),
        float_array("steady_gain", 0, "1/Pa", "A_0 per unit dynamic pressure, modes x modes, "
                    "row-major.").required(),
        float_array("lag_gain", 0, "1/Pa", "A_1 per unit dynamic pressure, row-major.")
            .required(),
        float_array("static_force", 0, "N m kg^-0.5", "f_a0, one per mode (empty: zero).")
            .default_to(std::vector<double>{}),
      }),
    }),
  });
  // clang-format on
}

}  // namespace

const schema::Key& case_schema() {
  static const schema::Key root = make_case_schema();
  return root;
}

std::string case_schema_markdown() {
  return schema::render_markdown(case_schema());
}

}  // namespace mtsflow::io
