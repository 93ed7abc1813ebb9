# The coupling of the physics modules (docs/theory/coupling.md): the time scales of a run, the
# loads per body, moving grids and their motion sources, the wall load and displacement transfer, the ROM/CSD sub-cycling and the
# ROM/CSD flutter analysis.
add_library(mtsflow_coupling
  body_loads.cpp
  flutter.cpp
  modal_motion.cpp
  motion_source.cpp
  moving_grid.cpp
  rom_csd.cpp
  structural_transfer.cpp
  time_scales.cpp
)
target_link_libraries(mtsflow_coupling
  PUBLIC mtsflow_rom mtsflow_structure mtsflow_rigid mtsflow_flow Eigen3::Eigen
  PRIVATE fmt::fmt mtsflow_options)
