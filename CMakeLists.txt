cmake_minimum_required(VERSION 3.25)
project(mtsflow VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Multi-time-scale CFD/CSD/RBD solver for elastic aircraft")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MTSFLOW_WERROR "Treat warnings as errors" OFF)
option(MTSFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MTSFLOW_NATIVE "Tune for the build machine's CPU (-march=native, not portable)" OFF)
option(MTSFLOW_BUILD_TESTS "Build the test suite" ON)
option(MTSFLOW_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)

# Project-wide warning and sanitizer flags, applied through one interface target.
add_library(mtsflow_options INTERFACE)
target_compile_options(mtsflow_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
if(MTSFLOW_WERROR)
  target_compile_options(mtsflow_options INTERFACE -Werror)
endif()
if(MTSFLOW_SANITIZE)
  target_compile_options(mtsflow_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize=vptr -fno-omit-frame-pointer)
  target_link_options(mtsflow_options INTERFACE -fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(MTSFLOW_NATIVE)
  target_compile_options(mtsflow_options INTERFACE -march=native)
endif()
target_compile_definitions(mtsflow_options INTERFACE
                           MTSFLOW_VERSION="${PROJECT_VERSION}"
                           MTSFLOW_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(engine)
add_subdirectory(graph)
add_subdirectory(io)
add_subdirectory(app)
if(MTSFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MTSFLOW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
