# 6-DOF rigid-body benchmark (included from bench/CMakeLists.txt).
add_executable(bench_rigid ${CMAKE_CURRENT_LIST_DIR}/bench_rigid.cpp)
target_link_libraries(bench_rigid PRIVATE mtsflow_rigid benchmark::benchmark mtsflow_options)
