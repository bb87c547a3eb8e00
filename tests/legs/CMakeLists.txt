walkvio_add_test(test_legs
  SOURCES test_forward_kinematics.cpp test_joint_interpolation.cpp test_jacobian_covariance.cpp test_inverse_kinematics.cpp
          test_bad_input.cpp test_joint_types.cpp test_contact_detector.cpp test_joint_smoothing.cpp test_unitree_models.cpp
  DEPS walkvio::legs)
target_include_directories(test_legs PRIVATE ${PROJECT_SOURCE_DIR}/tests)

