# ANYmal B. Keys: docs/legs.md.
urdf: ../../models/anymal_b.urdf   # relative to this file's folder
base_link: base
legs:                              # project leg -> URDF joints (hip to knee) and foot link
  LF: {joints: [LF_HAA, LF_HFE, LF_KFE], foot_link: LF_FOOT}
  RF: {joints: [RF_HAA, RF_HFE, RF_KFE], foot_link: RF_FOOT}
  LH: {joints: [LH_HAA, LH_HFE, LH_KFE], foot_link: LH_FOOT}
  RH: {joints: [RH_HAA, RH_HFE, RH_KFE], foot_link: RH_FOOT}
joint_order: [LF_HAA, LF_HFE, LF_KFE, RF_HAA, RF_HFE, RF_KFE,
              LH_HAA, LH_HFE, LH_KFE, RH_HAA, RH_HFE, RH_KFE]
# body = IMU = URDF imu_link; the published description has no IMU, so our model puts it at the
# base origin and the transform is the identity.
T_body_base:
  translation: [0, 0, 0]
  quaternion_wxyz: [1, 0, 0, 0]
foot_point_in_foot_link: [0, 0, 0.02325]  # foot sphere centre in <leg>_FOOT [m]
foot_radius_m: 0.031
encoder_noise_rad: 0.001                  # 1 sigma, used for the foot covariance
