mtsflow_add_test(test_rigid
  SOURCES
    test_mass_properties.cpp
    test_dynamics.cpp
    test_kinematics.cpp
    test_order.cpp
    test_torque_free.cpp
    test_attitude.cpp
    test_free_fall.cpp
    test_restart.cpp
  LIBS mtsflow_rigid)
