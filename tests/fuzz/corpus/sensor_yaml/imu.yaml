sensor_type: imu
rate_hz: 200
gyroscope_noise_density: 1.7e-4
gyroscope_random_walk: 1.9e-5
accelerometer_noise_density: 2.0e-3
accelerometer_random_walk: 3.0e-3
