urdf: robot.urdf
base_link: ~
legs:
  LF: {joints: [LF_HAA, LF_HFE, LF_KFE], foot_link: ~}
  RF: {joints: [RF_HAA, ~, RF_KFE], foot_link: RF_FOOT}
  LH: ~
  RH: {joints: [RH_HAA, RH_HFE, RH_KFE], foot_link: RH_FOOT}
joint_order: [LF_HAA, LF_HFE]
T_body_base: {translation: [0, 0, ~], quaternion_wxyz: [1, 0, 0, 0]}
foot_point_in_foot_link: null
foot_radius_m: ~
encoder_noise_rad:
