# engine/rom: 3211 signals, ARX identification, state spaces, ROM/CSD marching, flutter.
mtsflow_add_test(test_rom
  SOURCES test_signal_3211.cpp
  LIBS mtsflow_rom)
