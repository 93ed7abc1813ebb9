# The coupling of the physics modules (docs/theory/coupling.md): the time scales of a run, the
# ROM/CSD sub-cycling and the ROM/CSD flutter analysis.
add_library(mtsflow_coupling
  flutter.cpp
  rom_csd.cpp
  time_scales.cpp
)
target_link_libraries(mtsflow_coupling PUBLIC mtsflow_rom mtsflow_structure Eigen3::Eigen
                      PRIVATE fmt::fmt mtsflow_options)
