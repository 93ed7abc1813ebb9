# Tests for io/vtk: every file written is read back with VTK's own readers.
mtsflow_add_test(test_io_vtk
  SOURCES test_vtu_writer.cpp test_vtp_writer.cpp test_pvd_series.cpp test_write_errors.cpp
  LIBS mtsflow_io_vtk VTK::FiltersVerdict)
