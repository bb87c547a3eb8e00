<?xml version="1.0"?>
<!-- Lets roslaunch / rosrun find walkvio_node: the build assembles <build>/ros_package/walkvio/
     from this file, ros/launch, ros/config and the executables (apps/CMakeLists.txt). -->
<package format="2">
  <name>walkvio</name>
  <version>0.1.0</version>
  <description>walk-vio: stereo visual-inertial-leg odometry for legged robots (ROS1 node)</description>
  <maintainer email="walkvio@localhost">walk-vio developers</maintainer>
  <license>TBD</license>
  <exec_depend>roscpp</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
</package>
