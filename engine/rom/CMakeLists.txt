# ARX reduced-order model of the generalized aerodynamic forces (paper section 2.5, Eq. 10-12):
# 3211 training signals and spectra, MIMO ARX identification and order search, discrete and
# continuous state spaces.
add_library(mtsflow_rom
  arx.cpp
  arx_order_search.cpp
  arx_state_space.cpp
  samples.cpp
  lag_model.cpp
  rom_record.cpp
  signal_3211.cpp
)
target_link_libraries(mtsflow_rom PUBLIC mtsflow_engine Eigen3::Eigen PRIVATE fmt::fmt mtsflow_options)
