# io/rom: ROM files and ROM sample files.
mtsflow_add_test(test_io_rom SOURCES test_rom_file.cpp test_sample_file.cpp
  LIBS mtsflow_io_rom mtsflow_io_hdf5)
