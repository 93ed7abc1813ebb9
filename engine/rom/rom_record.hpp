#pragma once
// A trained ROM with everything needed to trust it (the content of a ROM file, io/rom): the ARX
// model of Eq. 10, the flight condition and step it was trained at, its errors, and a hash of the
// training data. Loading a ROM into a case checks the step and mode count (require_compatible).
#include <cstdint>
#include <string>

#include "engine/rom/arx.hpp"
#include "engine/rom/samples.hpp"

namespace mtsflow::rom {

/// The flight condition of the training samples (the ROM is valid there: fixed Mach, forces
/// scaled with the dynamic pressure q / q_train).
struct FlightCondition {
  double mach = 0.0;
  double angle_of_attack_deg = 0.0;
  double dynamic_pressure_pa = 0.0;
  double density_kg_m3 = 0.0;
};

struct RomRecord {
  ArxModel model;
  FlightCondition condition;
  double training_error = 0.0;   ///< relative RMS, simulation mode, training samples
  double verifying_error = 0.0;  ///< relative RMS, simulation mode, verifying samples
  std::uint64_t training_hash = 0;
  long training_steps = 0;
  std::string source;  ///< where the samples came from (file names)

  int mode_count() const { return model.input_count(); }
};

/// FNV-1a 64-bit hash of the time step and every input and output sample (bytes of the doubles,
/// column-major), so that a ROM names the exact data it was trained on.
std::uint64_t sample_hash(const Samples& samples);

/// Hex spelling of a hash (16 digits).
std::string hash_hex(std::uint64_t hash);

/// Throws InputError naming `rom_name` and `what` when the ROM's time step differs from
/// time_step_s by more than 1e-9 relative, or its mode count from mode_count.
void require_compatible(const RomRecord& rom, const std::string& rom_name, double time_step_s,
                        int mode_count, const std::string& what);

}  // namespace mtsflow::rom
