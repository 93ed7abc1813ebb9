# Flow solver benchmark (included from bench/CMakeLists.txt): one pseudo-time iteration at 1 and
# 2 threads, with the machine's second-core factor, copy bandwidth and the memory-traffic floor.
add_executable(bench_flow ${CMAKE_CURRENT_LIST_DIR}/bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE mtsflow_flow benchmark::benchmark mtsflow_options)
