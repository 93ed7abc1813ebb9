# Reference-case geometry (AGARD 445.6 wing, delta-wing store) and its grids (Gmsh OCC).
add_library(mtsflow_io_geometry
  geometry_spec.cpp
  section_table.cpp
  shapes.cpp
  store_measures.cpp
  validate.cpp
  occ_shapes.cpp
  grid_sizes.cpp
  grid_generate.cpp
  grid_boundary_layer.cpp
  wing_surface.cpp
  grid_cache.cpp
  grid_outputs.cpp
)
target_link_libraries(mtsflow_io_geometry PUBLIC mtsflow_io_gmsh mtsflow_structure mtsflow_engine
                      PRIVATE Gmsh::gmsh mtsflow_options)
