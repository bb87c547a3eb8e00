# walk-vio ros config for a Cerberus-style Unitree A1 log (docs/ros.md): RealSense D435 infrared
# stereo, the robot's IMU, joints and foot forces in one sensor_msgs/JointState.
# ASSUMPTIONS to check against your log (`rosbag info`, `rostopic echo -n1 /hardware_a1/joint_foot`):
#  - joint_foot carries the 12 joints in Unitree order FR FL RR RL (hip, thigh, calf) at indices
#    0..11 and the four foot contact forces [N] in effort[12..15] in the same FR FL RR RL order;
#  - the camera extrinsics below are PLACEHOLDERS (camera 20 cm ahead of the IMU, looking
#    forward): replace them with your Kalibr result, or point `calibration:` at a folder with
#    cam0/sensor.yaml, cam1/sensor.yaml and imu0/sensor.yaml.
# go1.yaml is the closest robot config in config/robots/ (same leg layout; A1 link lengths differ
# slightly: use an A1 robot config for accurate leg factors).
topics:
  cam0: /camera_forward/infra1/image_rect_raw
  cam1: /camera_forward/infra2/image_rect_raw
  cam0_info: /camera_forward/infra1/camera_info
  cam1_info: /camera_forward/infra2/camera_info
  imu: /hardware_a1/imu
  joints: /hardware_a1/joint_foot
  foot_forces: /hardware_a1/joint_foot
  contacts: ""
  ground_truth: ""
robot: go1
joints:
  # robot joint_order of config/robots/go1.yaml (FR, FL, RR, RL) -> message indices
  names: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
foot_forces:      # |f| per foot (LF = FL, RF = FR, LH = RL, RH = RR)
  LF: [13]
  RF: [12]
  LH: [15]
  RH: [14]
# p_body = T_body_cam * p_cam; camera z forward = body x.
T_body_cam0:
  rows: 4
  cols: 4
  data: [0, 0, 1, 0.2,
         -1, 0, 0, 0.025,
         0, -1, 0, 0.0,
         0, 0, 0, 1]
T_body_cam1:
  rows: 4
  cols: 4
  data: [0, 0, 1, 0.2,
         -1, 0, 0, -0.025,
         0, -1, 0, 0.0,
         0, 0, 0, 1]
frames: {world: world, body: trunk}
