# oneTBB flow graphs that wire the engine's stages into steps.
add_library(mtsflow_graph stage_graph.cpp)
target_include_directories(mtsflow_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mtsflow_graph PUBLIC TBB::tbb PRIVATE mtsflow_options)
