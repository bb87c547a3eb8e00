#pragma once
// The keys of the EuRoC-style mav0/<sensor>/sensor.yaml files that walk-vio both writes
// (dataset_writer.cpp) and reads (camera_yaml.cpp, imu_csv.cpp, leg_data.cpp), spelt once.

namespace walkvio::io::sensor_yaml {

// Every sensor.yaml.
inline constexpr const char* kTBS = "T_BS";  ///< T_body_sensor {cols, rows, data}
inline constexpr const char* kRateHz = "rate_hz";

// cam<i>/sensor.yaml
inline constexpr const char* kResolution = "resolution";  ///< [width, height]
inline constexpr const char* kCameraModel = "camera_model";
inline constexpr const char* kIntrinsics = "intrinsics";  ///< [fu, fv, cu, cv]
inline constexpr const char* kDistortionModel = "distortion_model";
inline constexpr const char* kDistortionCoefficients = "distortion_coefficients";

// imu0/sensor.yaml
inline constexpr const char* kGyroNoiseDensity = "gyroscope_noise_density";
inline constexpr const char* kGyroRandomWalk = "gyroscope_random_walk";
inline constexpr const char* kAccelNoiseDensity = "accelerometer_noise_density";
inline constexpr const char* kAccelRandomWalk = "accelerometer_random_walk";

// leg0/sensor.yaml
inline constexpr const char* kRobotModel = "robot_model";
inline constexpr const char* kJointNames = "joint_names";
inline constexpr const char* kLegs = "legs";
inline constexpr const char* kEncoderNoiseRad = "encoder_noise_rad";
inline constexpr const char* kFootRadiusM = "foot_radius_m";

}  // namespace walkvio::io::sensor_yaml
