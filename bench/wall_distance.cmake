# Wall-distance benchmark (included from bench/CMakeLists.txt): exact distances from every vertex
# of the medium reference grids to the wing and store walls at 1 and 2 threads, and the cost of
# an update after the store grid moves (refit or rebuild, then every distance again). The grids
# are read from (or generated once into) the build folder's grid_cache.
add_executable(bench_wall_distance ${CMAKE_CURRENT_LIST_DIR}/bench_wall_distance.cpp)
target_link_libraries(bench_wall_distance PRIVATE mtsflow_io_geometry benchmark::benchmark
                      mtsflow_options)
target_compile_definitions(bench_wall_distance PRIVATE
                           MTSFLOW_BENCH_GRID_CACHE="${CMAKE_CURRENT_BINARY_DIR}/grid_cache")
