// The typed builder: parses a case file, validates it against the schema, checks what the schema
// cannot express (unique names, box corners, radii, mesh files that exist) and reads the values.
#include "io/case/case.hpp"

#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "engine/core/error.hpp"
#include "io/case/case_rom.hpp"
#include "io/case/case_schema.hpp"
#include "io/case/schema.hpp"

namespace mtsflow::io {

namespace fs = std::filesystem;

namespace {

template <class E, std::size_t N>
E lookup(const std::array<NamedValue<E>, N>& table, const std::string& name, E fallback) {
  for (const auto& [n, value] : table) {
    if (n == name) return value;
  }
  return fallback;
}

template <class E, std::size_t N>
std::string_view name_in(const std::array<NamedValue<E>, N>& table, E value) {
  for (const auto& [name, v] : table) {
    if (v == value) return name;
  }
  return "?";
}

/// The value of [flow]'s `key` named in the case file, parsed once by `parse` (the engine's parser
/// of that option, whose names the schema allows: after validation it cannot fail); `value`
/// unchanged when the key is absent (a key that does not apply).
template <class T, class Parse>
void read_named(toml::node_view<const toml::node> flow, const std::string& key, T& value,
                Parse parse) {
  if (const auto name = flow[key].value<std::string>()) value = parse(*name, "flow." + key);
}

std::optional<Vec3> vec3(const toml::node* node) {
  const auto* arr = node ? node->as_array() : nullptr;
  if (!arr || arr->size() != 3) return std::nullopt;
  std::array<double, 3> v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto x = (*arr)[i].value<double>();
    if (!x) return std::nullopt;
    v[i] = *x;
  }
  return Vec3{v[0], v[1], v[2]};
}

std::string vec3_text(const Vec3& v) {
  std::string s = "[";  // appended piecewise: GCC 12 warns (-Wrestrict) on "[" + std::string
  s += schema::format_number(v.x);
  s += ", ";
  s += schema::format_number(v.y);
  s += ", ";
  s += schema::format_number(v.z);
  return s + "]";
}

void check_box(const toml::table& mesh, const std::string& path, Problems& problems) {
  const auto lo = vec3(mesh.get("min_m"));
  const auto hi = vec3(mesh.get("max_m"));
  if (!lo || !hi) return;
  if (hi->x > lo->x && hi->y > lo->y && hi->z > lo->z) return;
  problems.add(schema::position(mesh.get("max_m")->source()),
               "key '" + path + ".max_m': expected every component > min_m " + vec3_text(*lo) +
                   ", found " + vec3_text(*hi));
}

void check_sphere(const toml::table& mesh, const std::string& path, Problems& problems) {
  const auto inner = mesh["radius_inner_m"].value<double>();
  const auto outer = mesh["radius_outer_m"].value<double>();
  if (!inner || !outer || *outer > *inner) return;
  problems.add(schema::position(mesh.get("radius_outer_m")->source()),
               "key '" + path + ".radius_outer_m': expected a float > radius_inner_m (" +
                   schema::format_number(*inner) + "), found " + schema::format_number(*outer));
}

void check_airfoil(const toml::table& mesh, const std::string& path, Problems& problems) {
  const auto* cells = mesh.get_as<std::int64_t>("cells_airfoil");
  if (!cells || cells->get() % 2 == 0) return;
  problems.add(schema::position(cells->source()),
               "key '" + path +
                   ".cells_airfoil': expected an even integer (cells on the lower "
                   "and upper surface alike), found " +
                   std::to_string(cells->get()));
}

void check_file(const toml::table& mesh, const std::string& path, const fs::path& folder,
                Problems& problems) {
  const auto file = mesh["file"].value<std::string>();
  if (!file || file->empty()) return;
  const fs::path resolved = (folder / *file).lexically_normal();
  std::error_code ec;
  if (fs::is_regular_file(resolved, ec)) return;
  problems.add(schema::position(mesh.get("file")->source()),
               "key '" + path + ".file': expected an existing mesh file, found \"" + *file +
                   "\" (resolved to '" + resolved.string() + "', which " +
                   (fs::exists(resolved, ec) ? "is not a regular file" : "does not exist") + ")");
}

void check_structure(const toml::table& doc, const fs::path& folder, Problems& problems) {
  const auto* s = doc.get_as<toml::table>("structure");
  if (!s) return;
  if (const auto file = (*s)["modes_file"].value<std::string>(); file && !file->empty()) {
    const fs::path resolved = (folder / *file).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
      problems.add(schema::position(s->get("modes_file")->source()),
                   "key 'structure.modes_file': expected an existing file, found \"" + *file +
                       "\" (resolved to '" + resolved.string() + "')");
  }
  const auto* k = s->get_as<toml::array>("generalized_stiffness");
  const std::int64_t modes = (*s)["mode_count"].value_or(std::int64_t{4});
  if (k && static_cast<std::int64_t>(k->size()) < modes)
    problems.add(schema::position(k->source()),
                 "key 'structure.generalized_stiffness': expected at least mode_count = " +
                     std::to_string(modes) + " values, found " + std::to_string(k->size()));
}

/// A deform motion: a box with positive sides. (That the deformation keeps cells from folding is
/// checked where the grid's motion is set up, motion::check_deformation.)
void check_deform(const toml::table& motion, const std::string& path, Problems& problems) {
  if (motion["kind"].value_or(std::string()) != "deform") return;
  const auto lo = vec3(motion.get("box_min_m"));
  const auto hi = vec3(motion.get("box_max_m"));
  if (!lo || !hi) return;
  if (!(hi->x > lo->x && hi->y > lo->y && hi->z > lo->z)) {
    problems.add(schema::position(motion.get("box_max_m")->source()),
                 "key '" + path + ".box_max_m': expected every component > box_min_m " +
                     vec3_text(*lo) + ", found " + vec3_text(*hi));
  }
}

/// Checks across keys that the schema cannot express.
// [flow]: the free-stream pressure from at most one source, no-slip walls only with a viscous
// model.
void check_flow(const toml::table& doc, Problems& problems) {
  const auto* flow = doc.get_as<toml::table>("flow");
  if (!flow) return;
  if (const auto* re = flow->get("reynolds_number"); re && flow->contains("pressure_pa"))
    problems.add(schema::position(re->source()),
                 "key 'flow.reynolds_number': expected either reynolds_number (the pressure "
                 "follows from it) or pressure_pa, found both");
  const auto* model = flow->get_as<std::string>("model");
  const bool viscous = model && model->get() != "euler";
  const bool turbulent =
      model && (model->get() == "sa" || model->get() == "sa_neg" || model->get() == "sst");
  const auto* boundaries = flow->get_as<toml::array>("boundary");
  if (turbulent) {
    bool wall = false;
    for (std::size_t i = 0; boundaries && i < boundaries->size(); ++i) {
      const auto* b = (*boundaries)[i].as_table();
      const auto* kind = b ? b->get_as<std::string>("kind") : nullptr;
      wall = wall || (kind && kind->get() == "no_slip_wall");
    }
    if (!wall)
      problems.add(schema::position(model->source()),
                   "key 'flow.model': the turbulence model \"" + model->get() +
                       "\" needs at least one [[flow.boundary]] of kind \"no_slip_wall\" (its "
                       "wall distance), found none");
  }
  if (viscous || !boundaries) return;
  for (std::size_t i = 0; i < boundaries->size(); ++i) {
    const auto* b = (*boundaries)[i].as_table();
    const auto* kind = b ? b->get_as<std::string>("kind") : nullptr;
    if (kind && kind->get() == "no_slip_wall")
      problems.add(schema::position(kind->source()),
                   "key 'flow.boundary[" + std::to_string(i) +
                       "].kind': a no_slip_wall needs a viscous flow.model (laminar), found "
                       "model = \"" +
                       (model ? model->get() : std::string("euler")) + "\"");
  }
}

void check_grids(const toml::table& doc, const fs::path& folder, Problems& problems) {
  const auto* grids = doc["grid"].as_array();
  if (!grids) return;
  std::map<std::string, std::size_t> first_use;
  for (std::size_t i = 0; i < grids->size(); ++i) {
    const auto* grid = (*grids)[i].as_table();
    if (!grid) continue;
    const std::string path = "grid[" + std::to_string(i) + "]";
    if (const auto* name = grid->get_as<std::string>("name")) {
      const auto [it, inserted] = first_use.emplace(name->get(), i);
      if (!inserted) {
        problems.add(schema::position(name->source()),
                     "key '" + path + ".name': expected a unique grid name, found \"" +
                         name->get() + "\" again (first used by grid[" +
                         std::to_string(it->second) + "])");
      }
    }
    if (const auto* axis = (*grid)["motion"]["axis"].as_array(); axis && axis->size() == 3) {
      double length2 = 0.0;
      for (const toml::node& a : *axis) length2 += a.value_or(0.0) * a.value_or(0.0);
      if (!(length2 > 0.0))
        problems.add(schema::position(axis->source()),
                     "key '" + path + ".motion.axis': expected a non-zero vector, found zero");
    }
    if (const auto* m = grid->get_as<toml::table>("motion"))
      check_deform(*m, path + ".motion", problems);
    const auto* mesh = grid->get_as<toml::table>("mesh");
    const auto source = mesh ? (*mesh)["source"].value<std::string>() : std::nullopt;
    if (!source) continue;
    if (*source == "structured_box" || *source == "gmsh_box")
      check_box(*mesh, path + ".mesh", problems);
    if (*source == "gmsh_sphere_shell") check_sphere(*mesh, path + ".mesh", problems);
    if (*source == "gmsh_airfoil") check_airfoil(*mesh, path + ".mesh", problems);
    if (*source == "file") check_file(*mesh, path + ".mesh", folder, problems);
  }
}

MeshSpec read_mesh(toml::node_view<const toml::node> m, const fs::path& folder) {
  MeshSpec s;
  s.source = lookup(mesh_source_names, m["source"].value_or(std::string()), s.source);
  if (const auto file = m["file"].value<std::string>())
    s.file = (folder / *file).lexically_normal();
  s.element = lookup(box_pattern_names, m["element"].value_or(std::string()), s.element);
  s.min_m = vec3(m["min_m"].node()).value_or(s.min_m);
  s.max_m = vec3(m["max_m"].node()).value_or(s.max_m);
  if (const auto* cells = m["cells"].as_array()) {
    for (std::size_t i = 0; i < 3; ++i) {
      s.cells[i] = static_cast<int>((*cells)[i].value_or(std::int64_t{1}));
    }
  }
  s.perturbation = m["perturbation"].value_or(s.perturbation);
  s.size_m = m["size_m"].value_or(s.size_m);
  s.centre_m = vec3(m["centre_m"].node()).value_or(s.centre_m);
  s.radius_inner_m = m["radius_inner_m"].value_or(s.radius_inner_m);
  s.radius_outer_m = m["radius_outer_m"].value_or(s.radius_outer_m);
  s.size_wall_m = m["size_wall_m"].value_or(0.0);
  s.reference_grid = m["reference_grid"].value_or(s.reference_grid);
  s.level = m["level"].value_or(s.level);
  // Quasi-2-D grids: absent keys keep the generators' defaults.
  const auto count = [&](const char* key, int& value) {
    value = static_cast<int>(m[key].value_or(std::int64_t{value}));
  };
  GmshFlatPlateSpec& p = s.flat_plate;
  GmshAirfoilSpec& a = s.airfoil;
  if (const auto span = m["span_m"].value<double>()) p.span_m = a.span_m = *span;
  if (const auto h = m["first_cell_height_m"].value<double>())
    p.first_cell_height_m = a.first_cell_height_m = *h;
  p.plate_length_m = m["plate_length_m"].value_or(p.plate_length_m);
  p.upstream_m = m["upstream_m"].value_or(p.upstream_m);
  p.height_m = m["height_m"].value_or(p.height_m);
  count("cells_x_plate", p.cells_x_plate);
  count("cells_x_upstream", p.cells_x_upstream);
  count("cells_y", p.cells_y);
  p.first_cell_length_m = m["first_cell_length_m"].value_or(p.first_cell_length_m);
  p.growth_x = m["growth_x"].value_or(p.growth_x);
  p.growth_y = m["growth_y"].value_or(p.growth_y);
  a.farfield_chords = m["farfield_chords"].value_or(a.farfield_chords);
  count("cells_airfoil", a.cells_airfoil);
  count("cells_wake", a.cells_wake);
  count("cells_normal", a.cells_normal);
  a.growth = m["growth"].value_or(a.growth);
  a.le_spacing_m = m["le_spacing_m"].value_or(a.le_spacing_m);
  a.te_spacing_m = m["te_spacing_m"].value_or(a.te_spacing_m);
  if (const auto cells = m["cell_type"].value<std::string>()) {
    p.hexahedra = a.hexahedra = *cells == "hex";
  }
  return s;
}

GridSpec read_grid(const toml::table& g, const fs::path& folder) {
  GridSpec grid;
  grid.name = g["name"].value_or(std::string());
  grid.mesh = read_mesh(g["mesh"], folder);
  const auto motion = g["motion"];
  grid.motion = lookup(motion_kind_names, motion["kind"].value_or(std::string()), grid.motion);
  grid.rigid.velocity_m_per_s = vec3(motion["velocity_m_per_s"].node()).value_or(Vec3{});
  grid.rigid.angular_velocity_rad_per_s =
      vec3(motion["angular_velocity_rad_per_s"].node()).value_or(Vec3{});
  grid.rigid.centre_m = vec3(motion["centre_m"].node()).value_or(Vec3{});
  if (grid.motion == mesh::MotionKind::pitch) {
    const Vec3 axis = vec3(motion["axis"].node()).value_or(Vec3{0.0, 1.0, 0.0});
    grid.pitch.axis = norm(axis) > 0.0 ? (1.0 / norm(axis)) * axis : Vec3{0.0, 1.0, 0.0};
    grid.pitch.centre_m = grid.rigid.centre_m;
    grid.pitch.amplitude_rad =
        motion["amplitude_deg"].value_or(0.0) * 3.14159265358979323846 / 180.0;
    grid.pitch.frequency_hz = motion["frequency_hz"].value_or(0.0);
    grid.rigid.centre_m = Vec3{};
  }
  if (grid.motion == mesh::MotionKind::deform) {
    grid.deform.min_m = vec3(motion["box_min_m"].node()).value_or(Vec3{});
    grid.deform.max_m = vec3(motion["box_max_m"].node()).value_or(Vec3{});
    grid.deform.amplitude_m = motion["amplitude_m"].value_or(0.0);
    grid.deform.frequency_hz = motion["frequency_hz"].value_or(0.0);
    grid.deform.direction = vec3(motion["direction"].node()).value_or(Vec3{0.0, 0.0, 1.0});
    grid.deform.twist = motion["twist"].value_or(0.0);
  }
  return grid;
}

/// `has` tells which optional modules the file itself holds (apply_defaults creates every table).
struct Present {
  bool structure = false, rigid = false, rom = false, reference_model = false, flow = false;
};

Case read_case(const toml::table& doc, const fs::path& file, const fs::path& folder, Present has) {
  Case c;
  c.file = file;
  c.folder = folder;
  c.name = doc["case"]["name"].value_or(std::string());
  c.description = doc["case"]["description"].value_or(std::string());
  c.step_s = doc["time"]["step_s"].value_or(c.step_s);
  c.steps = doc["time"]["steps"].value_or(c.steps);
  c.output_directory =
      (folder / doc["output"]["directory"].value_or(std::string("output"))).lexically_normal();
  c.write_every_steps = doc["output"]["write_every_steps"].value_or(c.write_every_steps);
  c.checkpoint_every_steps =
      doc["output"]["checkpoint_every_steps"].value_or(c.checkpoint_every_steps);
  if (const auto* grids = doc["grid"].as_array()) {
    for (const toml::node& g : *grids) c.grids.push_back(read_grid(*g.as_table(), folder));
  }
  c.geometry.section_file =
      (folder / doc["geometry"]["section_file"].value_or(std::string())).lexically_normal();
  c.geometry.store_nose_m = vec3(doc["geometry"]["store_nose_m"].node()).value_or(Vec3{});
  c.geometry.boundary_layer = doc["geometry"]["boundary_layer"].value_or(false);
  c.geometry.boundary_layer_y_plus =
      doc["geometry"]["boundary_layer_y_plus"].value_or(c.geometry.boundary_layer_y_plus);
  c.geometry.boundary_layer_growth =
      doc["geometry"]["boundary_layer_growth"].value_or(c.geometry.boundary_layer_growth);
  if (const auto s = doc["structure"]; has.structure) {
    StructureSpec st;
    st.modes_file = (folder / s["modes_file"].value_or(std::string())).lexically_normal();
    st.mode_count = static_cast<int>(s["mode_count"].value_or(std::int64_t{4}));
    for (const toml::node& k : *s["generalized_stiffness"].as_array())
      st.generalized_stiffness.push_back(k.value_or(0.0));
    st.damping_ratio = s["damping_ratio"].value_or(0.0);
    st.release_load_n = vec3(s["release_load_n"].node()).value_or(Vec3{});
    st.attachment_point_m = vec3(s["attachment_point_m"].node()).value_or(Vec3{});
    if (const auto* v = s["initial_modal_velocity"].as_array())
      for (const toml::node& x : *v) st.initial_modal_velocity.push_back(x.value_or(0.0));
    st.hold = s["hold"].value_or(false);
    st.wall_marker = s["wall_marker"].value_or(std::string("wing"));
    st.deformation_radius_m = s["deformation_radius_m"].value_or(1.0);
    c.structure = st;
  }
  if (const auto r = doc["rigid"]; has.rigid) {
    RigidSpec rg;
    rg.mass_kg = r["mass_kg"].value_or(rg.mass_kg);
    if (const auto* inertia = r["inertia_kg_m2"].as_array())
      for (std::size_t i = 0; i < 6; ++i) rg.inertia_kg_m2[i] = (*inertia)[i].value_or(0.0);
    rg.quaternion = r["attitude"].value_or(std::string("quaternion")) == "quaternion";
    rg.position_m = vec3(r["position_m"].node()).value_or(Vec3{});
    rg.velocity_m_per_s = vec3(r["velocity_m_per_s"].node()).value_or(Vec3{});
    rg.angular_velocity_rad_per_s = vec3(r["angular_velocity_rad_per_s"].node()).value_or(Vec3{});
    rg.euler_angles_deg = vec3(r["euler_angles_deg"].node()).value_or(Vec3{});
    rg.gravity_m_per_s2 = r["gravity_m_per_s2"].value_or(rg.gravity_m_per_s2);
    rg.write_surface = r["write_surface"].value_or(false);
    rg.wall_marker = r["wall_marker"].value_or(std::string("store"));
    c.rigid = rg;
  }
  if (has.rom) c.rom = read_rom_spec(*doc["rom"].as_table(), folder, has.reference_model);
  if (const auto f = doc["flow"]; has.flow) {
    FlowSpec fl;
    fl.mach = f["mach"].value_or(fl.mach);
    fl.angle_of_attack_deg = f["angle_of_attack_deg"].value_or(0.0);
    fl.sideslip_deg = f["sideslip_deg"].value_or(0.0);
    fl.pressure_pa = f["pressure_pa"].value_or(fl.pressure_pa);
    fl.temperature_K = f["temperature_K"].value_or(fl.temperature_K);
    fl.reynolds_number = f["reynolds_number"].value_or(0.0);
    fl.reynolds_length_m = f["reynolds_length_m"].value_or(fl.reynolds_length_m);
    read_named(f, "model", fl.model, flow::parse_flow_model);
    read_named(f, "viscosity_law", fl.viscosity_law, flow::parse_viscosity_law);
    fl.viscosity_pa_s = f["viscosity_pa_s"].value_or(fl.viscosity_pa_s);
    fl.prandtl = f["prandtl"].value_or(fl.prandtl);
    fl.prandtl_turbulent = f["prandtl_turbulent"].value_or(fl.prandtl_turbulent);
    fl.turbulence_sweeps = static_cast<int>(f["turbulence_sweeps"].value_or(std::int64_t{1}));
    fl.turbulence_intensity = f["turbulence_intensity"].value_or(fl.turbulence_intensity);
    fl.eddy_viscosity_ratio = f["eddy_viscosity_ratio"].value_or(fl.eddy_viscosity_ratio);
    read_named(f, "flux", fl.flux, flow::parse_flux_scheme);
    fl.second_order = f["second_order"].value_or(true);
    fl.muscl_kappa = f["muscl_kappa"].value_or(fl.muscl_kappa);
    fl.first_order_iterations = f["first_order_iterations"].value_or(fl.first_order_iterations);
    fl.roe_low_mach_fix = f["roe_low_mach_fix"].value_or(false);
    read_named(f, "gradient", fl.gradient, flow::parse_gradient_method);
    read_named(f, "limiter", fl.limiter, flow::parse_limiter_kind);
    fl.venkat_k = f["venkat_k"].value_or(fl.venkat_k);
    fl.venkat_range_fraction = f["venkat_range_fraction"].value_or(fl.venkat_range_fraction);
    fl.cfl = f["cfl"].value_or(fl.cfl);
    fl.cfl_start = f["cfl_start"].value_or(fl.cfl_start);
    fl.cfl_ramp_iterations = f["cfl_ramp_iterations"].value_or(fl.cfl_ramp_iterations);
    fl.lusgs_omega = f["lusgs_omega"].value_or(fl.lusgs_omega);
    read_named(f, "implicit", fl.implicit, flow::parse_implicit_scheme);
    fl.strong_symmetry =
        lookup(imposition_names, f["symmetry"].value_or(std::string()), fl.strong_symmetry);
    fl.strong_slip_wall =
        lookup(imposition_names, f["slip_wall"].value_or(std::string()), fl.strong_slip_wall);
    fl.quasi_2d = f["quasi_2d"].value_or(fl.quasi_2d);
    fl.mode = lookup(flow_mode_names, f["mode"].value_or(std::string()), fl.mode);
    fl.time_scheme =
        lookup(time_scheme_names, f["time_scheme"].value_or(std::string()), fl.time_scheme);
    fl.inner_iterations = static_cast<int>(f["inner_iterations"].value_or(std::int64_t{50}));
    fl.inner_orders = f["inner_orders"].value_or(fl.inner_orders);
    fl.sgs_sweeps = static_cast<int>(f["sgs_sweeps"].value_or(std::int64_t{1}));
    fl.line_interior = f["line_interior"].value_or(false);
    fl.max_iterations = f["max_iterations"].value_or(fl.max_iterations);
    fl.residual_orders = f["residual_orders"].value_or(fl.residual_orders);
    fl.limiter_freeze_orders = f["limiter_freeze_orders"].value_or(0.0);
    fl.initial = lookup(initial_state_names, f["initial"].value_or(std::string()), fl.initial);
    fl.initial_iterations = f["initial_iterations"].value_or(fl.initial_iterations);
    fl.initial_orders = f["initial_orders"].value_or(fl.initial_orders);
    fl.reference_area_m2 = f["reference_area_m2"].value_or(1.0);
    fl.reference_length_m = f["reference_length_m"].value_or(1.0);
    fl.moment_centre_m = vec3(f["moment_centre_m"].node()).value_or(Vec3{});
    if (const auto* b = f["boundary"].as_array())
      for (std::size_t i = 0; i < b->size(); ++i) {
        const toml::table& e = *(*b)[i].as_table();
        fl.boundary.push_back(
            {e["marker"].value_or(std::string()),
             flow::parse_boundary_kind(e["kind"].value_or(std::string()),
                                       "flow.boundary[" + std::to_string(i) + "].kind"),
             e["pressure_pa"].value_or(0.0)});
      }
    c.flow = fl;
  }
  return c;
}

fs::path folder_of(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = file.empty() ? fs::current_path(ec) : fs::absolute(file, ec);
  return (file.empty() ? absolute : absolute.parent_path()).lexically_normal();
}

}  // namespace

std::string_view to_string(MeshSource source) {
  return name_in(mesh_source_names, source);
}

std::string_view to_string(mesh::MotionKind kind) {
  return name_in(motion_kind_names, kind);
}

std::string_view to_string(FlowMode mode) {
  return name_in(flow_mode_names, mode);
}

std::string_view to_string(flow::TimeScheme scheme) {
  return name_in(time_scheme_names, scheme);
}

std::string_view to_string(InitialState state) {
  return name_in(initial_state_names, state);
}

Case parse_case(std::string_view toml_text, const fs::path& file_for_messages) {
  const std::string file = file_for_messages.string();
  toml::table doc;
  try {
    doc = toml::parse(toml_text, std::string_view(file));
  } catch (const toml::parse_error& e) {
    Problems problems;
    problems.add(schema::position(e.source()), "malformed TOML: " + std::string(e.description()));
    problems.throw_if_any(file);
  }
  const fs::path folder = folder_of(file_for_messages);
  Problems problems;
  schema::validate(case_schema(), doc, problems);
  check_grids(doc, folder, problems);
  check_structure(doc, folder, problems);
  check_rom(doc, folder, problems);
  check_flow(doc, problems);
  if (doc.contains("flow") && !doc.contains("grid"))
    problems.add(schema::position(doc["flow"].node()->source()),
                 "table 'flow': expected a [[grid]] to solve the flow on, found none");
  if (!doc.contains("grid") && !doc.contains("structure") && !doc.contains("rigid") &&
      !doc.contains("rom"))
    problems.add(schema::position(doc.source()),
                 "expected at least one of [[grid]], [structure], [rigid] or [rom], found none");
  problems.throw_if_any(file);
  const auto* rom = doc.get_as<toml::table>("rom");
  const Present has{doc.contains("structure"), doc.contains("rigid"), rom != nullptr,
                    rom && rom->contains("reference_model"), doc.contains("flow")};
  schema::apply_defaults(case_schema(), doc);
  return read_case(doc, file_for_messages, folder, has);
}

Case load_case(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    throw InputError(file.string() + ": case file not found");
  }
  if (fs::is_directory(file, ec)) {
    throw InputError(file.string() + ": expected a case file, found a folder");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(file.string() + ": cannot read the case file");
  return parse_case(text.str(), file);
}

}  // namespace mtsflow::io
