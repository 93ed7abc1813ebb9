# ROM files (trained ARX models with their metadata) and ROM sample files (xi, f_a histories).
add_library(mtsflow_io_rom rom_file.cpp sample_file.cpp)
target_link_libraries(mtsflow_io_rom PUBLIC mtsflow_rom
                      PRIVATE mtsflow_io_hdf5 fmt::fmt mtsflow_options)
