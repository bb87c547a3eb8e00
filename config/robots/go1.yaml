# Unitree Go1 with the project's kinematic model models/go1.urdf (numbers from unitree_ros
# robots/go1_description/urdf/go1.urdf; docs/robot-models.md). Keys: docs/legs.md.
# Unitree legs map to project legs as LF=FL, RF=FR, LH=RL, RH=RR.
urdf: ../../models/go1.urdf   # relative to this file's folder
base_link: base                  # the URDF root; `trunk` hangs below it by an identity joint
legs:
  LF: {joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint], foot_link: FL_foot}
  RF: {joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint], foot_link: FR_foot}
  LH: {joints: [RL_hip_joint, RL_thigh_joint, RL_calf_joint], foot_link: RL_foot}
  RH: {joints: [RR_hip_joint, RR_thigh_joint, RR_calf_joint], foot_link: RR_foot}
# Order of the joint vectors: Unitree's SDK order (FR, FL, RR, RL); edit it to your data's columns.
joint_order: [FR_hip_joint, FR_thigh_joint, FR_calf_joint, FL_hip_joint, FL_thigh_joint, FL_calf_joint,
              RR_hip_joint, RR_thigh_joint, RR_calf_joint, RL_hip_joint, RL_thigh_joint, RL_calf_joint]
# body = IMU = URDF imu_link, at (-0.01592, -0.06659, -0.00617) in trunk (= base), not rotated:
# T_body_base = T_base_imu^-1.
T_body_base:
  translation: [0.01592, 0.06659, 0.00617]   # [m]
  quaternion_wxyz: [1, 0, 0, 0]
foot_point_in_foot_link: [0, 0, 0]     # foot sphere centre in <leg>_foot [m]
foot_radius_m: 0.02
encoder_noise_rad: 0.001               # 1 sigma, used for the foot covariance
