# tests for io/case
mtsflow_add_test(test_io_case
  SOURCES schema_test.cpp case_file_test.cpp case_viscous_test.cpp case_examples_test.cpp
          case_flow_options_test.cpp
  LIBS mtsflow_io_case)
