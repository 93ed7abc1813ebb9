# The `mtsflow` command line: a thin layer that parses, builds, runs and reports.
add_library(mtsflow_app_core
  flow_common.cpp flow_outputs.cpp flow_participant.cpp grid_participant.cpp grids.cpp
  info_command.cpp logging.cpp mesh_command.cpp modal.cpp progress.cpp pseudo_time_loop.cpp
  report.cpp rigid_participant.cpp rom_check.cpp rom_common.cpp rom_flutter.cpp rom_signal.cpp
  rom_train.cpp run_command.cpp structure_participant.cpp)
target_include_directories(mtsflow_app_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mtsflow_app_core
  PUBLIC mtsflow_engine mtsflow_graph mtsflow_io_case mtsflow_io_gmsh mtsflow_io_vtk
         mtsflow_io_hdf5 mtsflow_io_modes mtsflow_io_geometry mtsflow_io_rom mtsflow_structure
         mtsflow_rigid mtsflow_rom mtsflow_flow mtsflow_coupling
         spdlog::spdlog fmt::fmt
  PRIVATE mtsflow_options)

add_executable(mtsflow main.cpp)
target_link_libraries(mtsflow PRIVATE mtsflow_app_core CLI11::CLI11 mtsflow_options)
