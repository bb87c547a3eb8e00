robot_model: go2.urdf
rate_hz: 500
joint_names: [FL_hip_joint, FL_thigh_joint, FL_calf_joint, FR_hip_joint, FR_thigh_joint, FR_calf_joint]
encoder_noise_rad: 0.001
legs:
  LF: {source: FL}
  RF: FR
foot_radius_m: 0.022
