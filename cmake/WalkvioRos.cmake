# ROS1 support (issue 10): WALKVIO_WITH_ROS defaults to ON when Debian's ROS1 (Noetic-era)
# libraries are found, OFF otherwise; everything else builds without them.
#
# Only plain libraries and headers are looked up: the message packages' CMake configs pull in
# catkin (and rosbag_storage's pulls ament through pluginlib), neither of which this build wants.
# Provides the INTERFACE target walkvio_ros_deps (roscpp, rosbag_storage, message headers) and
# WALKVIO_ROSCORE / WALKVIO_ROSBAG for the integration test.

set(_walkvio_ros_libs roscpp rosbag_storage roslz4 rostime roscpp_serialization cpp_common
  rosconsole xmlrpcpp)
set(_walkvio_ros_missing "")
foreach(lib ${_walkvio_ros_libs})
  find_library(WALKVIO_ROS_LIB_${lib} NAMES ${lib})
  if(NOT WALKVIO_ROS_LIB_${lib})
    list(APPEND _walkvio_ros_missing lib${lib})
  endif()
endforeach()
# Headers: messages, rosbag, and the folders rosbag/bag.h includes from without a prefix.
set(_walkvio_ros_headers
  "rosbag/bag.h;ros/ros.h;sensor_msgs/Image.h;sensor_msgs/CompressedImage.h;sensor_msgs/Imu.h"
  "sensor_msgs/JointState.h;sensor_msgs/CameraInfo.h;nav_msgs/Odometry.h;nav_msgs/Path.h"
  "tf2_msgs/TFMessage.h;std_msgs/Header.h")
foreach(header ${_walkvio_ros_headers})
  string(MAKE_C_IDENTIFIER ${header} _id)
  find_path(WALKVIO_ROS_INC_${_id} ${header})
  if(NOT WALKVIO_ROS_INC_${_id})
    list(APPEND _walkvio_ros_missing ${header})
  endif()
endforeach()
set(_walkvio_ros_include_dirs "")
foreach(sub pluginlib class_loader rcpputils rcutils ament_index_cpp xmlrpcpp)
  find_path(WALKVIO_ROS_SUBINC_${sub} NAMES ${sub} PATH_SUFFIXES include)
  if(WALKVIO_ROS_SUBINC_${sub} AND IS_DIRECTORY ${WALKVIO_ROS_SUBINC_${sub}}/${sub})
    list(APPEND _walkvio_ros_include_dirs ${WALKVIO_ROS_SUBINC_${sub}}/${sub})
  else()
    list(APPEND _walkvio_ros_missing "include/${sub}")
  endif()
endforeach()
find_package(Boost QUIET COMPONENTS filesystem)

if(_walkvio_ros_missing OR NOT Boost_FOUND)
  set(_walkvio_ros_default OFF)
else()
  set(_walkvio_ros_default ON)
endif()
option(WALKVIO_WITH_ROS "Build the ROS1 module, bag support and walkvio_node" ${_walkvio_ros_default})

if(WALKVIO_WITH_ROS)
  if(_walkvio_ros_missing OR NOT Boost_FOUND)
    message(FATAL_ERROR "WALKVIO_WITH_ROS=ON but missing: ${_walkvio_ros_missing} "
      "(scripts/install-deps.sh installs them)")
  endif()
  add_library(walkvio_ros_deps INTERFACE)
  target_include_directories(walkvio_ros_deps SYSTEM INTERFACE ${_walkvio_ros_include_dirs})
  foreach(lib ${_walkvio_ros_libs})
    target_link_libraries(walkvio_ros_deps INTERFACE ${WALKVIO_ROS_LIB_${lib}})
  endforeach()
  target_link_libraries(walkvio_ros_deps INTERFACE Boost::filesystem)
  find_program(WALKVIO_ROSCORE roscore)
  find_program(WALKVIO_ROSBAG rosbag)
  message(STATUS "ROS1 support: ON (walkvio::ros, bag input, walkvio_node)")
else()
  if(_walkvio_ros_missing)
    message(STATUS "ROS1 support: OFF (not found: ${_walkvio_ros_missing})")
  else()
    message(STATUS "ROS1 support: OFF (WALKVIO_WITH_ROS=OFF)")
  endif()
endif()
