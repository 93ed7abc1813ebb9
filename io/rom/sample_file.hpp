#pragma once
// Sample files of the ROM (paper section 2.5): the inputs xi (generalized displacements) and the
// outputs f_a (generalized aerodynamic forces) at every time level t_k = t_0 + k ts.
//
// The format is that of a history (io/hdf5/history.hpp), so that a forced-motion CFD run's
// history can be trained on directly: HDF5 (.h5) or its CSV copy (.csv) with the columns
//   step, time_s, xi_1 .. xi_n, fa_1 .. fa_n
// (a unit in brackets after a CSV column name is allowed and ignored; other columns are ignored;
// the fa columns may be absent for a pure input signal). Times must be uniformly spaced: ts is
// their spacing.
#include <string>

#include "engine/rom/samples.hpp"

namespace mtsflow::io {

/// Writes samples to path (.h5) and its CSV copy (same path, .csv), times t_k = k ts.
/// Failures: RunError naming the file.
void write_samples(const std::string& path, const rom::Samples& samples);

/// Reads a sample file (.h5 or .csv by extension). InputError naming the file (and line) for a
/// missing file, malformed CSV, no xi_1 column, gaps in the xi/fa numbering, fewer than 2 rows,
/// non-uniform times, or non-finite values. samples.name is the path.
rom::Samples read_samples(const std::string& path);

}  // namespace mtsflow::io
