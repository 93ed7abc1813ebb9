# ParaView output: .vtu volume snapshots, .vtp marker surfaces, .pvd time series.
add_library(mtsflow_io_vtk
  field.cpp
  pvd_series.cpp
  vtk_xml.cpp
  vtp_writer.cpp
  vtu_writer.cpp
)
# VTK is public: the public headers do not include it, but the tests read files back with it.
target_link_libraries(mtsflow_io_vtk
  PUBLIC mtsflow_engine VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOXML
         VTK::IOXMLParser
  PRIVATE mtsflow_options)
