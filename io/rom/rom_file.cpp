#include "io/rom/rom_file.hpp"

#include <fmt/core.h>

#include <cstdint>

#include "engine/core/error.hpp"
#include "engine/rom/arx_state_space.hpp"
#include "io/hdf5/checkpoint.hpp"

namespace mtsflow::io {
namespace {

constexpr std::int64_t format_version = 1;
constexpr const char* kind = "mtsflow_rom";

std::vector<double> row_major(const Eigen::MatrixXd& m) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(m(i, j));
  return out;
}

class Reader {
 public:
  Reader(std::string path, CheckpointData data) : path_(std::move(path)), data_(std::move(data)) {}

  [[noreturn]] void fail(const std::string& entry, const std::string& what) const {
    throw InputError(fmt::format("{}: ROM file entry '{}': {}", path_, entry, what));
  }
  const std::vector<double>& reals(const std::string& name) const {
    const auto it = data_.reals.find(name);
    if (it == data_.reals.end()) fail(name, "missing");
    return it->second;
  }
  double real(const std::string& name) const {
    const std::vector<double>& v = reals(name);
    if (v.size() != 1) fail(name, fmt::format("expected 1 value, found {}", v.size()));
    return v.front();
  }
  std::vector<std::int64_t> integers(const std::string& name, std::size_t count) const {
    const auto it = data_.integers.find(name);
    if (it == data_.integers.end()) fail(name, "missing");
    if (it->second.size() != count)
      fail(name, fmt::format("expected {} values, found {}", count, it->second.size()));
    return it->second;
  }
  std::string string(const std::string& name) const {
    const auto it = data_.strings.find(name);
    if (it == data_.strings.end()) fail(name, "missing");
    return it->second;
  }
  Eigen::MatrixXd matrix(const std::string& name, Eigen::Index rows, Eigen::Index cols) const {
    const std::vector<double>& v = reals(name);
    if (v.size() != static_cast<std::size_t>(rows * cols))
      fail(name, fmt::format("expected {} x {} = {} values, found {}", rows, cols, rows * cols,
                             v.size()));
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = v[static_cast<std::size_t>(i * cols + j)];
    return m;
  }

 private:
  std::string path_;
  CheckpointData data_;
};

}  // namespace

void write_rom(const std::string& path, const rom::RomRecord& r) {
  const rom::ArxModel& m = r.model;
  CheckpointData d;
  d.strings["kind"] = kind;
  d.strings["training/hash"] = rom::hash_hex(r.training_hash);
  d.strings["training/source"] = r.source;
  d.integers["rom/format_version"] = {format_version};
  d.integers["rom/orders"] = {m.orders.na, m.orders.nb};
  d.integers["rom/shape"] = {m.output_count(), m.input_count()};
  d.integers["training/steps"] = {r.training_steps};
  d.reals["rom/time_step_s"] = {m.time_step_s};
  for (int i = 0; i < m.orders.na; ++i) d.reals[fmt::format("rom/A/{}", i + 1)] = row_major(m.a[i]);
  for (int i = 0; i < m.orders.nb; ++i) d.reals[fmt::format("rom/B/{}", i)] = row_major(m.b[i]);
  d.reals["rom/intercept"] = row_major(m.intercept);
  const rom::RomStateSpace eq11 = rom::discrete_state_space(m);
  d.reals["rom/f_a0"] = row_major(eq11.f_a0);
  d.reals["eq11/A"] = row_major(eq11.a);
  d.reals["eq11/B"] = row_major(eq11.b);
  d.reals["eq11/C"] = row_major(eq11.c);
  d.reals["eq11/D"] = row_major(eq11.d);
  d.reals["condition/mach"] = {r.condition.mach};
  d.reals["condition/angle_of_attack_deg"] = {r.condition.angle_of_attack_deg};
  d.reals["condition/dynamic_pressure_pa"] = {r.condition.dynamic_pressure_pa};
  d.reals["condition/density_kg_m3"] = {r.condition.density_kg_m3};
  d.reals["errors/training"] = {r.training_error};
  d.reals["errors/verifying"] = {r.verifying_error};
  write_checkpoint(path, d);
}

rom::RomRecord read_rom(const std::string& path) {
  CheckpointData data = read_checkpoint(path);
  const auto k = data.strings.find("kind");
  if (k == data.strings.end() || k->second != kind) {
    throw InputError(fmt::format("{}: not a ROM file (expected kind '{}', found '{}')", path, kind,
                                 k == data.strings.end() ? "none" : k->second));
  }
  const Reader in(path, std::move(data));
  const std::int64_t version = in.integers("rom/format_version", 1)[0];
  if (version != format_version)
    in.fail("rom/format_version", fmt::format("expected {}, found {}", format_version, version));
  const std::vector<std::int64_t> orders = in.integers("rom/orders", 2);
  const std::vector<std::int64_t> shape = in.integers("rom/shape", 2);
  if (orders[0] < 1 || orders[1] < 1 || orders[0] > 1000 || orders[1] > 1000)
    in.fail("rom/orders", fmt::format("expected na, nb >= 1, found {}, {}", orders[0], orders[1]));
  if (shape[0] < 1 || shape[1] < 1 || shape[0] > 100000 || shape[1] > 100000)
    in.fail("rom/shape", fmt::format("expected positive sizes, found {}, {}", shape[0], shape[1]));
  rom::RomRecord r;
  rom::ArxModel& m = r.model;
  m.orders = {static_cast<int>(orders[0]), static_cast<int>(orders[1])};
  const Eigen::Index ny = shape[0], nu = shape[1];
  m.time_step_s = in.real("rom/time_step_s");
  if (!(m.time_step_s > 0.0)) in.fail("rom/time_step_s", "expected a positive time step");
  for (int i = 0; i < m.orders.na; ++i)
    m.a.push_back(in.matrix(fmt::format("rom/A/{}", i + 1), ny, ny));
  for (int i = 0; i < m.orders.nb; ++i)
    m.b.push_back(in.matrix(fmt::format("rom/B/{}", i), ny, nu));
  m.intercept = in.matrix("rom/intercept", ny, 1);
  r.condition.mach = in.real("condition/mach");
  r.condition.angle_of_attack_deg = in.real("condition/angle_of_attack_deg");
  r.condition.dynamic_pressure_pa = in.real("condition/dynamic_pressure_pa");
  r.condition.density_kg_m3 = in.real("condition/density_kg_m3");
  r.training_error = in.real("errors/training");
  r.verifying_error = in.real("errors/verifying");
  r.training_steps = static_cast<long>(in.integers("training/steps", 1)[0]);
  r.source = in.string("training/source");
  const std::string hash = in.string("training/hash");
  try {
    std::size_t used = 0;
    r.training_hash = std::stoull(hash, &used, 16);
    if (used != hash.size() || hash.size() != 16) throw std::invalid_argument(hash);
  } catch (const std::exception&) {
    in.fail("training/hash", "expected 16 hexadecimal digits, found '" + hash + "'");
  }
  return r;
}

}  // namespace mtsflow::io
