mtsflow_add_test(test_graph SOURCES test_stage_graph.cpp test_pseudo_time_graph.cpp
  LIBS mtsflow_graph)
