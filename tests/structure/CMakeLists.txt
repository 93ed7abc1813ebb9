# engine/structure and io/modes: modal model, plate spline, SILMS order/stability, static
# deformation, mode-table reader.
mtsflow_add_test(test_structure
  SOURCES test_modal_model.cpp test_plate_spline.cpp test_silms_order.cpp test_silms_agard.cpp
          test_silms_stability.cpp test_static_deformation.cpp test_mode_data.cpp
  LIBS mtsflow_structure mtsflow_io_modes)
