mtsflow_add_test(test_io_hdf5
  SOURCES test_history.cpp test_history_restart.cpp test_checkpoint.cpp test_corrupt_files.cpp
  LIBS mtsflow_io_hdf5)
# test_corrupt_files.cpp edits files with the HDF5 C API to make objects go missing.
if(TARGET HDF5::HDF5)
  target_link_libraries(test_io_hdf5 PRIVATE HDF5::HDF5)
else()
  target_include_directories(test_io_hdf5 SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(test_io_hdf5 PRIVATE ${HDF5_C_LIBRARIES})
endif()
