camera: {rate_hz: ~, enabled: null, p_base_cam0_m: [0.4, ~, 0.1]}
imu:
  rate_hz:
  vibration: ~
encoders: null
start_time_ns: ~
