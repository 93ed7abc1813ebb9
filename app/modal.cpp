#include "app/modal.hpp"

#include <vector>

#include "io/modes/modes_csv.hpp"

namespace mtsflow::app {

structure::ModalModel load_model(const io::StructureSpec& s) {
  const structure::ModeShapes shapes = io::read_modes_csv(s.modes_file, s.mode_count);
  structure::ModalKeys keys;
  keys.stiffness = "structure.generalized_stiffness";
  keys.modes = "structure.modes_file";
  structure::ModalModel model =
      structure::make_modal_model(shapes, s.generalized_stiffness, s.mode_count, keys);
  if (s.damping_ratio > 0) {
    const std::vector<double> zeta(static_cast<std::size_t>(s.mode_count), s.damping_ratio);
    model.damping = structure::modal_damping(model, zeta, "structure.damping_ratio");
  }
  return model;
}

}  // namespace mtsflow::app
