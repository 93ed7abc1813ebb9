# Each I/O concern is its own small library so that apps and tests link only what they use.
add_subdirectory(vtk)
add_subdirectory(hdf5)
add_subdirectory(case)
add_subdirectory(gmsh)
add_subdirectory(modes)
add_subdirectory(geometry)
add_subdirectory(rom)
