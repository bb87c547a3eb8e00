estimator:
  failure: ~
  keyframe: {min_parallax_px: ~, min_tracked: 10}
imu: {accel_noise_inflation: ~}
pipeline: {threaded:}
legs:
  adaptive: {gamma_form: null, gamma_min: ~}
