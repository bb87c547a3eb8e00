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
  window_size: 17                 # [px] KLT window (17 costs half of 21 in OpenCV, same accuracy)
  flow_back: true                 # forward-backward check (VINS flow_back)
  flow_back_threshold: 0.5        # [px]
  ransac: true                    # fundamental-matrix RANSAC (VINS has it off)
  F_threshold: 1.0                # [px] (VINS F_threshold)
  equalize: false                 # CLAHE (VINS equalize)
  stereo_track: true
  stereo_max_vertical_px: 2.0
legs:                             # leg factors (vio-leg, walk-vio, leg-inertial; the mode switches them on)
  weight: 1.0                     # fixed factor on the leg residual in vio-leg: r* = weight r_L
  foot_sigma_m: 0.001             # foot point uncertainty per end (contact geometry) [m]
  slip_sigma_m_s: 0.01            # foot drift speed in contact, 1 sigma: adds (sigma dt)^2 [m/s]
  loss: cauchy                    # robust loss on the whitened leg residual: none, huber, cauchy
  loss_scale: 1.0
  gate: true                      # chi-square gate against slip (drops the foot's interval)
  gate_chi2: 11.34                # 3 dof, p = 0.99
  max_sample_gap_s: 0.05          # joint/contact samples farther apart give no factor [s]
  wait_for_data_s: 0.2            # a frame waits this long (IMU time) for late joint data [s]
  frame_rate_hz: 20.0             # leg-inertial: window frames per second
  adaptive:                       # walk-vio's adaptive weight Gamma
    gamma_form: paper             # paper: Gamma = P Lambda^1/2; principal: Lambda^1/2 P^T
    lambda_ref_px2: 20.0          # Lambda / lambda_ref = 1 gives weight 1 [px^2]
    gamma_min: 1.0                # clamp of sqrt(Lambda / lambda_ref): legs never weaker than vio-leg
    gamma_max: 4.0
    min_frames: 3                 # fewer window frames with motion: Gamma = I
  contact:                        # where contacts come from
    source: flags                 # flags (contacts.csv; forces if absent), force, probability
    force_on_N: 12.0              # |f| above: contact starts (hysteresis) [N]
    force_off_N: 6.0              # |f| below: contact ends [N]
    min_hold_s: 0.0               # a change must persist this long (debounce) [s]
    force_mid_N: 9.0              # probability: sigmoid((|f| - mid) / scale) [N]
    force_scale_N: 3.0            # [N]
    probability_threshold: 0.5
    probability_band: 0.4         # probability hysteresis: on at threshold + band/2, off below - band/2
    kinematic_weight: 2.0         # log-odds weight of the stance-velocity agreement term
    kinematic_sigma_m_s: 0.15     # [m/s] spread of that agreement
