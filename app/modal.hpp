#pragma once
// The carrier wing's modal model from a case's [structure] table (mass-normalised shapes: M = I,
// K = diag(generalized_stiffness), G = 2 zeta omega), shared by `run` and `rom`.
#include "engine/structure/modal_model.hpp"
#include "io/case/case.hpp"

namespace mtsflow::app {

/// Reads the modes file and builds the model; InputError naming the [structure] keys.
structure::ModalModel load_model(const io::StructureSpec& s);

}  // namespace mtsflow::app
