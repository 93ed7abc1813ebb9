add_library(mtsflow_engine
  mesh/box_mesh.cpp
  motion/ale_face_speed.cpp
  motion/deformation.cpp
  motion/prescribed_motion.cpp
  motion/rigid_motion.cpp
  motion/wall_distance.cpp
  mesh/cell_dual.cpp
  mesh/colouring.cpp
  mesh/edges.cpp
  mesh/median_dual.cpp
  mesh/cell_pieces.cpp
  mesh/implicit_lines.cpp
  mesh/mesh.cpp
  mesh/prism_layer.cpp
  mesh/prism_layer_checks.cpp
  mesh/quality.cpp
  mesh/renumber.cpp
  mesh/swept_volume.cpp
  mesh/topology.cpp
  mesh/vertex_graph.cpp
)
target_include_directories(mtsflow_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mtsflow_engine PUBLIC TBB::tbb PRIVATE embree mtsflow_options)
add_subdirectory(rigid)
add_subdirectory(structure)
add_subdirectory(rom)
add_subdirectory(flow)
