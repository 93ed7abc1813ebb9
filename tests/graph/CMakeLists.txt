mtsflow_add_test(test_graph SOURCES test_stage_graph.cpp test_stage_graph_nodes.cpp
  test_stage_graph_nesting.cpp test_pseudo_time_graph.cpp test_physical_step_graph.cpp
  LIBS mtsflow_graph)
