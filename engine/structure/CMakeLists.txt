# Modal structural dynamics (paper section 2.3): modal model, plate-spline mode interpolation,
# generalized forces, static deformation and the second-order semi-implicit integrator (SILMS).
add_library(mtsflow_structure
  modal_model.cpp
  plate_spline.cpp
  silms.cpp
  silms_stability.cpp
  state_space.cpp
  static_deflection.cpp
  surface_modes.cpp
)
# Eigen3::Eigen is an imported target: its headers are SYSTEM includes, out of the warnings' reach.
target_link_libraries(mtsflow_structure PUBLIC mtsflow_engine Eigen3::Eigen PRIVATE mtsflow_options)
