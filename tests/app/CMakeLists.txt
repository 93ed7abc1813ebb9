mtsflow_add_test(test_app SOURCES test_cli.cpp test_rom_cli.cpp test_flow_cli.cpp test_coupled_cli.cpp test_rigid_flow_cli.cpp
  LIBS mtsflow_io_vtk mtsflow_io_hdf5 mtsflow_io_gmsh mtsflow_io_rom mtsflow_rigid)
target_compile_definitions(test_app PRIVATE MTSFLOW_EXE="$<TARGET_FILE:mtsflow>")
add_dependencies(test_app mtsflow)
find_package(VTK 9 REQUIRED COMPONENTS IOXML)
target_link_libraries(test_app PRIVATE VTK::IOXML)

# The participants of a run built in-process, as `mtsflow run` builds them.
mtsflow_add_test(test_app_core SOURCES test_coupling_participants.cpp LIBS mtsflow_app_core)
