# walkvio::ros: rosbag input/output, message conversions and the ROS1 node (docs/ros.md).
# Built only with WALKVIO_WITH_ROS (cmake/WalkvioRos.cmake); the core modules
# know nothing of ROS.
if(NOT WALKVIO_WITH_ROS)
  return()
endif()
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
walkvio_add_library(ros
  SOURCES
    ros_config.cpp
    messages.cpp
    bag_reader.cpp
    bag_writer.cpp
    dataset_export.cpp
    vio_node.cpp
    bag_dataset.cpp
  PUBLIC_DEPS walkvio::core walkvio::io walkvio::odometry walkvio::estimator walkvio::vision walkvio_ros_deps
    ${OpenCV_LIBS}
  PRIVATE_DEPS yaml-cpp)
