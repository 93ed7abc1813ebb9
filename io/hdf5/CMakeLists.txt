# HDF5 time histories (with a CSV copy) and checkpoints. HDF5 stays an implementation detail: no
# public header includes it.
add_library(mtsflow_io_hdf5
  h5_handle.cpp
  h5_file.cpp
  h5_array.cpp
  history.cpp
  history_csv.cpp
  history_read.cpp
  checkpoint_write.cpp
  checkpoint_read.cpp
)
target_link_libraries(mtsflow_io_hdf5 PUBLIC mtsflow_engine PRIVATE mtsflow_options)
# HDF5 headers as SYSTEM includes so that their macros do not trip the project's warnings.
if(TARGET HDF5::HDF5)
  get_target_property(_mtsflow_hdf5_includes HDF5::HDF5 INTERFACE_INCLUDE_DIRECTORIES)
  if(_mtsflow_hdf5_includes)
    target_include_directories(mtsflow_io_hdf5 SYSTEM PRIVATE ${_mtsflow_hdf5_includes})
  endif()
  target_link_libraries(mtsflow_io_hdf5 PRIVATE HDF5::HDF5)
else()
  target_include_directories(mtsflow_io_hdf5 SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_libraries(mtsflow_io_hdf5 PRIVATE ${HDF5_C_LIBRARIES})
endif()
target_compile_definitions(mtsflow_io_hdf5 PRIVATE ${HDF5_C_DEFINITIONS})
