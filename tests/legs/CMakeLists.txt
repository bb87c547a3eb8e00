find_package(yaml-cpp REQUIRED)

walkvio_add_test(test_legs
  SOURCES test_forward_kinematics.cpp test_jacobian_covariance.cpp test_inverse_kinematics.cpp
          test_bad_input.cpp test_joint_types.cpp
  DEPS walkvio::legs)
target_include_directories(test_legs PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The robot config loader belongs to io; its source is compiled in directly so these tests do not
# wait for the io target.
walkvio_add_test(test_robot_config_yaml
  SOURCES test_robot_config_yaml.cpp ${PROJECT_SOURCE_DIR}/src/walkvio/io/robot_config_yaml.cpp
  DEPS walkvio::legs yaml-cpp)
target_include_directories(test_robot_config_yaml PRIVATE ${PROJECT_SOURCE_DIR}/tests)
