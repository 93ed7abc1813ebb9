mtsflow_add_test(test_motion
  SOURCES test_rigid_motion.cpp test_ale_face_speed.cpp test_deformation.cpp
          test_wall_distance.cpp
  LIBS mtsflow_engine)
