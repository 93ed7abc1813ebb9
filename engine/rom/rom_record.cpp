#include "engine/rom/rom_record.hpp"

#include <fmt/core.h>
#include <cmath>
#include <cstring>

#include "engine/core/error.hpp"

namespace mtsflow::rom {

namespace {

constexpr std::uint64_t fnv_offset = 14695981039346656037ULL, fnv_prime = 1099511628211ULL;

void mix(std::uint64_t& h, double value) {
  unsigned char bytes[sizeof(double)];
  std::memcpy(bytes, &value, sizeof(double));
  for (unsigned char b : bytes) {
    h ^= b;
    h *= fnv_prime;
  }
}

}  // namespace

std::uint64_t sample_hash(const Samples& samples) {
  std::uint64_t h = fnv_offset;
  mix(h, samples.time_step_s);
  for (const Eigen::MatrixXd* m : {&samples.u, &samples.y}) {
    mix(h, static_cast<double>(m->rows()));
    mix(h, static_cast<double>(m->cols()));
    for (Eigen::Index k = 0; k < m->size(); ++k) mix(h, m->data()[k]);
  }
  return h;
}

std::string hash_hex(std::uint64_t hash) {
  return fmt::format("{:016x}", hash);
}

void require_compatible(const RomRecord& rom, const std::string& rom_name, double time_step_s,
                        int mode_count, const std::string& what) {
  const double ts = rom.model.time_step_s;
  if (!(std::abs(time_step_s - ts) <= 1e-9 * ts)) {
    throw InputError(fmt::format("{}: trained at time step {:.9g} s, but {} uses {:.9g} s",
                                 rom_name, ts, what, time_step_s));
  }
  if (rom.mode_count() != mode_count) {
    throw InputError(fmt::format("{}: trained on {} modes, but {} has {} modes", rom_name,
                                 rom.mode_count(), what, mode_count));
  }
}

}  // namespace mtsflow::rom
