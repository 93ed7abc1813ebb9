include(GoogleTest)

# Adds a GoogleTest executable NAME from SOURCES linked to LIBS, registered with ctest.
function(mtsflow_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main mtsflow_options)
  # GoogleTest's header, parsed once per test executable instead of once per file (about 2 s a
  # file under the sanitizers): CI's build time.
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
  target_compile_definitions(${name} PRIVATE
                             MTSFLOW_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp_${name}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(mesh)
add_subdirectory(motion)
add_subdirectory(graph)
add_subdirectory(rigid)
add_subdirectory(structure)
add_subdirectory(rom)
add_subdirectory(flow)
add_subdirectory(io_vtk)
add_subdirectory(io_hdf5)
add_subdirectory(io_rom)
add_subdirectory(io_case)
add_subdirectory(io_gmsh)
add_subdirectory(geometry)
add_subdirectory(app)
