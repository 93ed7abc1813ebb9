# Benchmarks (Google Benchmark). Run them with bench/run.sh; results go to bench/results/*.json.
add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE mtsflow_engine benchmark::benchmark mtsflow_options)
include(rigid.cmake)
include(structure.cmake)
include(rom.cmake)
include(flow.cmake)
include(wall_distance.cmake)
include(graph.cmake)
