# Step-graph overhead benchmark (included from bench/CMakeLists.txt): a physical-step-shaped
# StageGraph of empty stages against a serial loop, at 1 and 2 threads.
add_executable(bench_graph ${CMAKE_CURRENT_LIST_DIR}/bench_graph.cpp)
target_link_libraries(bench_graph PRIVATE mtsflow_graph benchmark::benchmark mtsflow_options)
