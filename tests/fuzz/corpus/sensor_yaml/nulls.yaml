%YAML:1.0
T_BS: {cols: 4, rows: ~, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, ~]}
rate_hz: ~
resolution: [752, null]
camera_model: pinhole
intrinsics: [458.6, 457.3, 367.2, 248.4]
distortion_model: ~
distortion_coefficients: [0, 0, 0, 0]
gyroscope_noise_density: ~
gyroscope_random_walk: null
accelerometer_noise_density:
accelerometer_random_walk: 0.003
robot_model: ~
joint_names: ~
encoder_noise_rad: ~
foot_radius_m: null
legs: ~
