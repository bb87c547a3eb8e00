<?xml version="1.0"?>
<!-- walk-vio kinematic model of ANYmal C (links, joints, foot spheres, IMU; no meshes or inertia).
     Numbers from the published anymal_c_simple_description (BSD-3-Clause, ANYbotics).
     Every frame is parallel to base at q = 0; HAA turns about +x, HFE and KFE about +y. -->
<robot name="anymal_c">
  <link name="base"/>
  <link name="imu_link"/>
  <joint name="imu_joint" type="fixed">
    <parent link="base"/>
    <child link="imu_link"/>
    <origin xyz="0.2488 0.00835 0.04628" rpy="0 0 1.5707963267948966"/>
  </joint>
  <!-- LF -->
  <link name="LF_HIP"/>
  <link name="LF_THIGH"/>
  <link name="LF_SHANK"/>
  <link name="LF_FOOT">
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="LF_HAA" type="revolute">
    <parent link="base"/>
    <child link="LF_HIP"/>
    <origin xyz="0.2999 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.49" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_HFE" type="revolute">
    <parent link="LF_HIP"/>
    <child link="LF_THIGH"/>
    <origin xyz="0.0599 0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_KFE" type="revolute">
    <parent link="LF_THIGH"/>
    <child link="LF_SHANK"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LF_SHANK_TO_FOOT" type="fixed">
    <parent link="LF_SHANK"/>
    <child link="LF_FOOT"/>
    <origin xyz="0.08795 0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <!-- RF -->
  <link name="RF_HIP"/>
  <link name="RF_THIGH"/>
  <link name="RF_SHANK"/>
  <link name="RF_FOOT">
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="RF_HAA" type="revolute">
    <parent link="base"/>
    <child link="RF_HIP"/>
    <origin xyz="0.2999 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.49" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_HFE" type="revolute">
    <parent link="RF_HIP"/>
    <child link="RF_THIGH"/>
    <origin xyz="0.0599 -0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_KFE" type="revolute">
    <parent link="RF_THIGH"/>
    <child link="RF_SHANK"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RF_SHANK_TO_FOOT" type="fixed">
    <parent link="RF_SHANK"/>
    <child link="RF_FOOT"/>
    <origin xyz="0.08795 -0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <!-- LH -->
  <link name="LH_HIP"/>
  <link name="LH_THIGH"/>
  <link name="LH_SHANK"/>
  <link name="LH_FOOT">
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="LH_HAA" type="revolute">
    <parent link="base"/>
    <child link="LH_HIP"/>
    <origin xyz="-0.2999 0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.72" upper="0.49" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_HFE" type="revolute">
    <parent link="LH_HIP"/>
    <child link="LH_THIGH"/>
    <origin xyz="-0.0599 0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_KFE" type="revolute">
    <parent link="LH_THIGH"/>
    <child link="LH_SHANK"/>
    <origin xyz="0 0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="LH_SHANK_TO_FOOT" type="fixed">
    <parent link="LH_SHANK"/>
    <child link="LH_FOOT"/>
    <origin xyz="-0.08795 0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
  <!-- RH -->
  <link name="RH_HIP"/>
  <link name="RH_THIGH"/>
  <link name="RH_SHANK"/>
  <link name="RH_FOOT">
    <collision>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="RH_HAA" type="revolute">
    <parent link="base"/>
    <child link="RH_HIP"/>
    <origin xyz="-0.2999 -0.104 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.49" upper="0.72" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_HFE" type="revolute">
    <parent link="RH_HIP"/>
    <child link="RH_THIGH"/>
    <origin xyz="-0.0599 -0.08381 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_KFE" type="revolute">
    <parent link="RH_THIGH"/>
    <child link="RH_SHANK"/>
    <origin xyz="0 -0.1003 -0.285" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-9.42477796077" upper="9.42477796077" effort="80" velocity="7.5"/>
  </joint>
  <joint name="RH_SHANK_TO_FOOT" type="fixed">
    <parent link="RH_SHANK"/>
    <child link="RH_FOOT"/>
    <origin xyz="-0.08795 -0.01305 -0.33797" rpy="0 0 0"/>
  </joint>
</robot>
