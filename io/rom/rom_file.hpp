#pragma once
// ROM files: a trained ARX model (paper Eq. 10) with its metadata, in HDF5 through the checkpoint
// layer (io/hdf5/checkpoint.hpp), so that it is written atomically and read back bit-exactly.
//
// Layout (rom_format_version 1); every matrix is stored row-major with its shape:
//   strings  kind = "mtsflow_rom", training/hash (16 hex digits), training/source
//   integers rom/format_version = [1], rom/orders = [na, nb], rom/shape = [outputs, inputs],
//            training/steps = [N]
//   reals    rom/time_step_s, rom/A/<i> (i = 1..na), rom/B/<i> (i = 0..nb-1), rom/intercept,
//            rom/f_a0 (static force, informative), condition/{mach, angle_of_attack_deg,
//            dynamic_pressure_pa, density_kg_m3}, errors/{training, verifying},
//            eq11/{A, B, C, D} (the discrete state space of Eq. 11, for use outside mtsflow)
#include <string>

#include "engine/rom/rom_record.hpp"

namespace mtsflow::io {

/// Writes the ROM to path (tmp + fsync + rename). Failures: RunError naming the file.
void write_rom(const std::string& path, const rom::RomRecord& rom);

/// Reads a ROM file. Missing file, not HDF5, not a ROM file, another format version, missing or
/// mis-sized entries: InputError naming the file and the entry.
rom::RomRecord read_rom(const std::string& path);

}  // namespace mtsflow::io
