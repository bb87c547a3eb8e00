camera: {enabled: false}
imu: {rate_hz: 400, gyro_bias_initial_rad_s: [0.001, 0, 0]}
start_time_ns: 1000000000
