# 6-DOF rigid-body dynamics of the store (paper section 2.4): mass properties, Eq. 8 dynamics,
# Eq. 9 / quaternion kinematics, second-order implicit midpoint integrator.
add_library(mtsflow_rigid
  attitude.cpp
  dynamics.cpp
  integrator.cpp
  invariants.cpp
  mass_properties.cpp
  state.cpp
)
target_link_libraries(mtsflow_rigid PUBLIC mtsflow_engine Eigen3::Eigen PRIVATE mtsflow_options)
