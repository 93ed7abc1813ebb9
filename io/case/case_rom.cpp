#include "io/case/case_rom.hpp"

#include <string>
#include <vector>

#include "io/case/schema.hpp"

namespace mtsflow::io {

namespace fs = std::filesystem;

namespace {

std::vector<double> floats(const toml::node_view<const toml::node> node) {
  std::vector<double> out;
  if (const auto* a = node.as_array())
    for (const toml::node& v : *a) out.push_back(v.value_or(0.0));
  return out;
}

fs::path resolved(const std::string& file, const fs::path& folder) {
  return file.empty() ? fs::path() : (folder / file).lexically_normal();
}

}  // namespace

void check_rom(const toml::table& doc, const fs::path& folder, Problems& problems) {
  const auto* rom = doc.get_as<toml::table>("rom");
  if (!rom) return;
  const auto* ratios = (*rom)["signal"]["amplitude_ratios"].as_array();
  const std::size_t n = ratios ? ratios->size() : 4;
  const std::string modes = " (the mode count, from rom.signal.amplitude_ratios)";
  if (const auto* s = doc.get_as<toml::table>("structure")) {
    const std::int64_t structure_modes = (*s)["mode_count"].value_or(std::int64_t{4});
    if (static_cast<std::size_t>(structure_modes) != n) {
      const toml::node* where = ratios ? static_cast<const toml::node*>(ratios) : rom;
      problems.add(schema::position(where->source()),
                   "key 'rom.signal.amplitude_ratios': expected one ratio per mode of "
                   "[structure] (mode_count = " +
                       std::to_string(structure_modes) + "), found " + std::to_string(n));
    }
  }
  if (const auto* m = (*rom)["reference_model"].as_table()) {
    const auto expect = [&](const char* key, std::size_t count, bool may_be_empty) {
      const auto* a = (*m)[key].as_array();
      if (!a || a->size() == count || (may_be_empty && a->empty())) return;
      problems.add(schema::position(a->source()),
                   std::string("key 'rom.reference_model.") + key + "': expected " +
                       std::to_string(count) + " values" +
                       (count == n ? modes : " (mode count squared, row-major)") + ", found " +
                       std::to_string(a->size()));
    };
    expect("lag_rates_per_s", n, false);
    expect("steady_gain", n * n, false);
    expect("lag_gain", n * n, false);
    expect("static_force", n, true);
  }
  if (const auto* f = (*rom)["flutter"].as_table()) {
    const double lo = (*f)["q_min_pa"].value_or(0.0), hi = (*f)["q_max_pa"].value_or(2e4);
    if (hi <= lo && f->contains("q_max_pa"))
      problems.add(schema::position(f->get("q_max_pa")->source()),
                   "key 'rom.flutter.q_max_pa': expected a value above q_min_pa = " +
                       schema::format_number(lo) + ", found " + schema::format_number(hi));
    if (const auto* t = f->get("torsion_mode"); t && t->value_or(std::int64_t{2}) > std::int64_t(n))
      problems.add(schema::position(t->source()),
                   "key 'rom.flutter.torsion_mode': expected a mode in 1.." + std::to_string(n) +
                       modes + ", found " + std::to_string(t->value_or(std::int64_t{0})));
  }
  if (const auto* t = (*rom)["training"].as_table()) {
    for (const char* key : {"training_samples", "verifying_samples"}) {
      const auto* v = t->get_as<std::string>(key);
      if (!v || v->get().empty()) continue;
      const fs::path p = resolved(v->get(), folder);
      std::error_code ec;
      if (!fs::is_regular_file(p, ec))
        problems.add(schema::position(v->source()), std::string("key 'rom.training.") + key +
                                                        "': expected an existing file, "
                                                        "found \"" +
                                                        v->get() + "\" (resolved to '" +
                                                        p.string() + "')");
    }
  }
}

RomSpec read_rom_spec(const toml::table& rom, const fs::path& folder, bool has_reference_model) {
  RomSpec r;
  const toml::node_view<const toml::node> t{static_cast<const toml::node&>(rom)};
  r.time_step_s = t["time_step_s"].value_or(r.time_step_s);
  r.mach = t["mach"].value_or(0.0);
  r.angle_of_attack_deg = t["angle_of_attack_deg"].value_or(0.0);
  r.dynamic_pressure_pa = t["dynamic_pressure_pa"].value_or(0.0);
  r.density_kg_m3 = t["density_kg_m3"].value_or(0.0);
  r.rom_file = t["rom_file"].value_or(std::string("rom/rom.h5"));
  const auto s = t["signal"];
  r.signal.max_frequency_hz = s["max_frequency_hz"].value_or(r.signal.max_frequency_hz);
  r.signal.amplitude = s["amplitude"].value_or(r.signal.amplitude);
  r.signal.amplitude_ratios = floats(s["amplitude_ratios"]);
  r.signal.gap_units = s["gap_units"].value_or(r.signal.gap_units);
  r.signal.lead_units = s["lead_units"].value_or(r.signal.lead_units);
  r.signal.verifying_steps = s["verifying_steps"].value_or(r.signal.verifying_steps);
  r.signal.verifying_amplitude_fraction =
      s["verifying_amplitude_fraction"].value_or(r.signal.verifying_amplitude_fraction);
  const auto tr = t["training"];
  r.training.training_samples = resolved(tr["training_samples"].value_or(std::string()), folder);
  r.training.verifying_samples = resolved(tr["verifying_samples"].value_or(std::string()), folder);
  r.training.na_max = static_cast<int>(tr["na_max"].value_or(std::int64_t{4}));
  r.training.nb_max = static_cast<int>(tr["nb_max"].value_or(std::int64_t{4}));
  r.training.tikhonov = tr["tikhonov"].value_or(0.0);
  r.training.static_term = tr["static_term"].value_or(true);
  const auto f = t["flutter"];
  r.flutter.q_min_pa = f["q_min_pa"].value_or(r.flutter.q_min_pa);
  r.flutter.q_max_pa = f["q_max_pa"].value_or(r.flutter.q_max_pa);
  r.flutter.scan_points = static_cast<int>(f["scan_points"].value_or(std::int64_t{200}));
  r.flutter.semi_chord_m = f["semi_chord_m"].value_or(r.flutter.semi_chord_m);
  r.flutter.torsion_mode = static_cast<int>(f["torsion_mode"].value_or(std::int64_t{2}));
  r.flutter.mass_ratio = f["mass_ratio"].value_or(0.0);
  if (has_reference_model) {
    const auto m = t["reference_model"];
    r.reference_model =
        RomSpec::ReferenceModel{floats(m["lag_rates_per_s"]), floats(m["steady_gain"]),
                                floats(m["lag_gain"]), floats(m["static_force"])};
  }
  return r;
}

}  // namespace mtsflow::io
