add_library(mtsflow_engine
  mesh/mesh.cpp
)
target_include_directories(mtsflow_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mtsflow_engine PUBLIC TBB::tbb PRIVATE mtsflow_options)
