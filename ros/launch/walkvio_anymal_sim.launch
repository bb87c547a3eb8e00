<!-- walk-vio on the simulated ANYmal C (walkvio sim) (docs/ros.md). Needs ROS_PACKAGE_PATH=<build>/ros_package.
     roslaunch walkvio walkvio_anymal_sim.launch [ros_config:=FILE] [config:=FILE] [mode:=walk-vio] -->
<launch>
  <arg name="ros_config" default="$(find walkvio)/config/anymal_sim.yaml"/>
  <arg name="config" default=""/>
  <arg name="mode" default="walk-vio"/>
  <arg name="robot" default=""/>
  <node pkg="walkvio" type="walkvio_node" name="walkvio" output="screen" required="true">
    <param name="ros_config" value="$(arg ros_config)"/>
    <param name="config" value="$(arg config)"/>
    <param name="mode" value="$(arg mode)"/>
    <param name="robot" value="$(arg robot)"/>
  </node>
</launch>
