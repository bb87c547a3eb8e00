# walk-vio estimator configuration (`walkvio run --config FILE`). Every key is optional; the
# values below are the defaults. Unknown keys are errors. A VINS-Fusion config file (OpenCV
# "%YAML:1.0" format, its key names) is accepted as well.
estimator:
  window_size: 10                 # frames in the window besides the newest (VINS WINDOW_SIZE)
  gravity_m_s2: 9.81              # VINS g_norm
  use_imu: true                   # false: stereo-only odometry, IMU factors off (VINS use_imu)
  estimate_extrinsics: false      # camera-IMU extrinsics as free parameters (VINS estimate_extrinsic)
  estimate_td: false              # camera-IMU time offset as a free parameter (VINS estimate_td)
  td_s: 0.0                       # camera stamp + td = IMU time [s]
  min_observations: 4             # frames a feature needs to enter the optimization
  outlier_reprojection_px: 3.0    # features with a larger mean reprojection error are removed
  max_depth_m: 60.0               # farther triangulated points are not used [m]
  initial_accel_bias_sigma: 0.1   # prior on the first window's accelerometer bias [m/s^2]
  initial_gyro_bias_sigma: 0.01   # prior on the first window's gyroscope bias [rad/s]
  repropagate_accel_bias: 0.1     # bias change that triggers re-integration [m/s^2]
  repropagate_gyro_bias: 0.01     # [rad/s]
  solver:
    max_num_iterations: 8         # VINS max_num_iterations
    max_solver_time_s: 0.04       # wall-time budget per optimization (VINS max_solver_time)
    reprojection_huber_px: 1.0    # Huber threshold on the weighted reprojection residual
    reprojection_sigma_px: 1.5    # pixel noise behind the reprojection weight focal / sigma
  keyframe:
    min_parallax_px: 10.0         # mean parallax for a keyframe (VINS keyframe_parallax)
    min_tracked: 20               # fewer tracked features force a keyframe
    min_long_tracks: 40           # fewer features tracked >= 4 frames force a keyframe
  failure:
    enabled: true                 # detection and re-initialization
    max_accel_bias: 2.5           # [m/s^2]
    max_gyro_bias: 1.0            # [rad/s]
    max_position_jump_m: 1.0      # between consecutive frames
    max_rotation_jump_deg: 50.0
    min_tracked_features: 4       # fewer in the newest frame for lost_frames frames: failure
    lost_frames: 10
# imu: overrides the dataset's imu0/sensor.yaml (densities, Kalibr conventions)
#   accel_noise_density: 2.0e-3   # [m/s^2/sqrt(Hz)]
#   gyro_noise_density: 1.7e-4    # [rad/s/sqrt(Hz)]
#   accel_random_walk: 3.0e-3     # [m/s^3/sqrt(Hz)]
#   gyro_random_walk: 2.0e-5      # [rad/s^2/sqrt(Hz)]
#   max_sample_gap_s: 0.05        # longer sample intervals are gaps
#   gap_accel_sigma: 2.0          # [m/s^2] unknown acceleration over a gap
#   gap_gyro_sigma: 0.5           # [rad/s] unknown angular rate over a gap
tracker:
  max_cnt: 150                    # features per frame (VINS max_cnt)
  min_dist: 30                    # [px] (VINS min_dist)
  quality_level: 0.01
  block_size: 3
  pyramid_levels: 3
  window_size: 21                 # [px] KLT window
  flow_back: true                 # forward-backward check (VINS flow_back)
  flow_back_threshold: 0.5        # [px]
  ransac: true                    # fundamental-matrix RANSAC (VINS has it off)
  F_threshold: 1.0                # [px] (VINS F_threshold)
  equalize: false                 # CLAHE (VINS equalize)
  stereo_track: true
  stereo_max_vertical_px: 2.0
