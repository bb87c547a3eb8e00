# Unitree Go2 with the project's kinematic model models/go2.urdf (numbers from unitree_ros
# robots/go2_description/urdf/go2_description.urdf; docs/robot-models.md). Keys: docs/legs.md.
# Unitree legs map to project legs as LF=FL, RF=FR, LH=RL, RH=RR.
urdf: ../../models/go2.urdf   # relative to this file's folder
base_link: base
legs:
  LF: {joints: [FL_hip_joint, FL_thigh_joint, FL_calf_joint], foot_link: FL_foot}
  RF: {joints: [FR_hip_joint, FR_thigh_joint, FR_calf_joint], foot_link: FR_foot}
  LH: {joints: [RL_hip_joint, RL_thigh_joint, RL_calf_joint], foot_link: RL_foot}
  RH: {joints: [RR_hip_joint, RR_thigh_joint, RR_calf_joint], foot_link: RR_foot}
# Order of the joint_states.csv columns (as in the go2_mujoco_sim fixture's leg0/sensor.yaml).
joint_order: [FL_hip_joint, FL_thigh_joint, FL_calf_joint, FR_hip_joint, FR_thigh_joint, FR_calf_joint,
              RL_hip_joint, RL_thigh_joint, RL_calf_joint, RR_hip_joint, RR_thigh_joint, RR_calf_joint]
# body = IMU = URDF link `imu`, at (-0.02557, 0, 0.04232) in base, not rotated: T_body_base =
# T_base_imu^-1. A dataset's mav0/body.yaml may override this (the go2_mujoco_sim fixture's IMU
# signals are those of the base origin, so its body.yaml has the identity).
T_body_base:
  translation: [0.02557, 0, -0.04232]   # [m]
  quaternion_wxyz: [1, 0, 0, 0]
foot_point_in_foot_link: [-0.002, 0, 0]  # foot sphere centre in <leg>_foot [m]
foot_radius_m: 0.022
encoder_noise_rad: 0.001                 # 1 sigma, used for the foot covariance
