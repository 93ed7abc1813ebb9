# Reader of modal deflection tables (the AGARD 445.6 modes_121node_dz.csv format).
add_library(mtsflow_io_modes modes_csv.cpp)
target_link_libraries(mtsflow_io_modes PUBLIC mtsflow_structure PRIVATE mtsflow_options)
