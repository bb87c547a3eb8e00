<?xml version="1.0"?>
<!-- walk-vio kinematic model of ANYmal B (links, joints, foot spheres, IMU; no meshes or inertia).
     Numbers from the published anymal_b_simple_description (BSD-3-Clause, ANYbotics); that
     description has no IMU, so imu_link is placed at the base origin (body = base).
     Every frame is parallel to base at q = 0; HAA turns about +x, HFE and KFE about +y. -->
<robot name="anymal_b">
  <link name="base"/>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base"/>
    <child link="imu_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- LF -->
  <link name="LF_HIP"/>
  <link name="LF_THIGH"/>
  <link name="LF_SHANK"/>
  <link name="LF_FOOT">
    <collision>
      <origin xyz="0 0 0.02325" rpy="0 0 0"/>
      <geometry><sphere radius="0.031"/></geometry>
    </collision>
  </link>
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.277 0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.0635 0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LF_SHANK_TO_FOOT" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.1 -0.02 -0.32125" rpy="0 0 0"/>
  </joint>
  <!-- RF -->
  <link name="RF_HIP"/>
  <link name="RF_THIGH"/>
  <link name="RF_SHANK"/>
  <link name="RF_FOOT">
    <collision>
      <origin xyz="0 0 0.02325" rpy="0 0 0"/>
      <geometry><sphere radius="0.031"/></geometry>
    </collision>
  </link>
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.277 -0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.0635 -0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RF_SHANK_TO_FOOT" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.1 0.02 -0.32125" rpy="0 0 0"/>
  </joint>
  <!-- LH -->
  <link name="LH_HIP"/>
  <link name="LH_THIGH"/>
  <link name="LH_SHANK"/>
  <link name="LH_FOOT">
    <collision>
      <origin xyz="0 0 0.02325" rpy="0 0 0"/>
      <geometry><sphere radius="0.031"/></geometry>
    </collision>
  </link>
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.277 0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.0635 0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="LH_SHANK_TO_FOOT" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.1 -0.02 -0.32125" rpy="0 0 0"/>
  </joint>
  <!-- RH -->
  <link name="RH_HIP"/>
  <link name="RH_THIGH"/>
  <link name="RH_SHANK"/>
  <link name="RH_FOOT">
    <collision>
      <origin xyz="0 0 0.02325" rpy="0 0 0"/>
      <geometry><sphere radius="0.031"/></geometry>
    </collision>
  </link>
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.277 -0.116 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.0635 -0.041 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.109 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42" upper="9.42" effort="80" velocity="15"/>
  </joint>
  <joint name="RH_SHANK_TO_FOOT" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.1 0.02 -0.32125" rpy="0 0 0"/>
  </joint>
</robot>
