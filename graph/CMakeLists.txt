# oneTBB flow graphs that wire the engine's stages into steps and iterations.
add_library(mtsflow_graph stage_graph.cpp stage_graph_dot.cpp pseudo_time_graph.cpp physical_step_graph.cpp)
target_include_directories(mtsflow_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mtsflow_graph PUBLIC TBB::tbb mtsflow_flow PRIVATE mtsflow_options)
