# engine/rom: 3211 signals, ARX identification, state spaces (Eq. 10-12).
mtsflow_add_test(test_rom
  SOURCES test_signal_3211.cpp test_arx.cpp test_arx_lag_model.cpp test_rom_state_space.cpp
  LIBS mtsflow_rom)
