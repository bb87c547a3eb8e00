# ANYmal C (the project's default robot). Keys: docs/legs.md.
urdf: ../../models/anymal_c.urdf   # relative to this file's folder
base_link: base
legs:                              # project leg -> URDF joints (hip to knee) and foot link
  LF: {joints: [LF_HAA, LF_HFE, LF_KFE], foot_link: LF_FOOT}
  RF: {joints: [RF_HAA, RF_HFE, RF_KFE], foot_link: RF_FOOT}
  LH: {joints: [LH_HAA, LH_HFE, LH_KFE], foot_link: LH_FOOT}
  RH: {joints: [RH_HAA, RH_HFE, RH_KFE], foot_link: RH_FOOT}
joint_order: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE,
              LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]
# body = IMU = URDF imu_link, at (0.2488, 0.00835, 0.04628) in base, yawed +90 deg:
# T_body_base = T_base_imu^-1.
T_body_base:
  translation: [-0.00835, 0.2488, -0.04628]                        # [m]
  quaternion_wxyz: [0.7071067811865476, 0, 0, -0.7071067811865476]  # yaw -90 deg
foot_point_in_foot_link: [0, 0, 0.0225]   # foot sphere centre in <leg>_FOOT [m]
foot_radius_m: 0.03
encoder_noise_rad: 0.001                  # 1 sigma, used for the foot covariance
