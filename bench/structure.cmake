# Benchmark of engine/structure (included from bench/CMakeLists.txt): SILMS steps per second.
add_executable(bench_structure ${CMAKE_CURRENT_LIST_DIR}/bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE mtsflow_structure benchmark::benchmark
                      mtsflow_options)
