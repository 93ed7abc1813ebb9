# Finds every third-party dependency; all come from Debian 12 packages (scripts/install-deps.sh).
find_package(TBB REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML IOXMLParser FiltersVerdict)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG QUIET)

# HDF5: the serial C library; Debian keeps its headers in include/hdf5/serial.
set(HDF5_PREFER_PARALLEL OFF)
find_package(HDF5 REQUIRED COMPONENTS C)

# CLI11 is header-only; Debian 12's package may ship no CMake config.
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Gmsh: libgmsh-dev ships no CMake config, so find the header and library by hand.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
add_library(Gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(Gmsh::gmsh PROPERTIES IMPORTED_LOCATION ${GMSH_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${GMSH_INCLUDE_DIR})

if(MTSFLOW_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MTSFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
