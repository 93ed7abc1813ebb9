# ARX identification time versus sample count and orders; the order search of the reference case.
add_executable(bench_rom bench_rom.cpp)
target_link_libraries(bench_rom PRIVATE mtsflow_rom benchmark::benchmark mtsflow_options)
