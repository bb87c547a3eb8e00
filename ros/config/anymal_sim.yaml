# walk-vio ros config for the simulated ANYmal C (`walkvio sim`, config/sim/sensors.yaml defaults),
# docs/ros.md. `walkvio sim --bag X.bag` / `walkvio convert` also write X.ros.yaml, which points
# at the exact calibration of that sequence (X.calib/); this file instead takes the intrinsics
# from the bag's CameraInfo and the rig extrinsics of the default simulated sensor head below.
topics:
  cam0: /cam0/image_raw          # sensor_msgs/Image mono8 (append /compressed for png)
  cam1: /cam1/image_raw
  cam0_info: /cam0/camera_info
  cam1_info: /cam1/camera_info
  imu: /imu0
  joints: /joint_states          # 12 joints by name (LF_HAA ... RH_KFE), position + velocity
  foot_forces: /foot_forces      # effort of LF_fx ... RH_fz, body frame [N]
  contacts: /contacts            # position of LF RF LH RH: 1 contact, 0 swing
  ground_truth: /ground_truth
robot: anymal_c
# p_body = T_body_cam * p_cam: the default simulated stereo head (20 deg down, 5 cm baseline)
T_body_cam0:
  rows: 4
  cols: 4
  data: [-1, 0, 0, 0.016649999999999967,
         0, 0.1736481776669303, -0.9848077530122082, -0.18120000000000006,
         0, -0.9848077530122082, -0.17364817766693053, 0.053720000000000004,
         0, 0, 0, 1]
T_body_cam1:
  rows: 4
  cols: 4
  data: [-1, 0, 0, -0.03335000000000006,
         0, 0.1736481776669303, -0.9848077530122082, -0.18120000000000006,
         0, -0.9848077530122082, -0.17364817766693053, 0.053720000000000004,
         0, 0, 0, 1]
frames: {world: world, body: body}
