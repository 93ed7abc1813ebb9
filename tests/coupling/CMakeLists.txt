# engine/coupling: time scales, body loads, wall transfer, ROM/CSD sub-cycling and flutter.
mtsflow_add_test(test_coupling
  SOURCES test_time_scales.cpp test_body_loads.cpp test_structural_transfer.cpp
          test_rom_csd.cpp test_flutter.cpp
  LIBS mtsflow_coupling mtsflow_io_modes)
