find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)

walkvio_add_library(legs
  SOURCES leg_kinematics.cpp contact_detector.cpp joint_interpolation.cpp joint_smoothing.cpp detail/kdl_model.cpp detail/joint_chain.cpp
          detail/leg_ik.cpp
  PUBLIC_DEPS walkvio::core Eigen3::Eigen
  PRIVATE_DEPS urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})
target_include_directories(walkvio_legs SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
