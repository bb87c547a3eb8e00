# walkvio::odometry: the system on top of the estimator (docs/layers.md). One Config holding
# every setting and its loader (ours or VINS-Fusion's file), the modes as presets of it, the
# dataset folder as a measurement source (with the readers of other modules' types: camera
# calibration, robot config, IMU noise), the front-end + estimator pipeline, the run loop and
# its statistics.
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
walkvio_add_library(odometry
  SOURCES
    config_loader.cpp
    mode.cpp
    camera_yaml.cpp
    robot_config_yaml.cpp
    imu_noise_yaml.cpp
    dataset_folder.cpp
    frame_prefetcher.cpp
    vio_pipeline.cpp
    run_dataset.cpp
    run_stats.cpp
  PUBLIC_DEPS walkvio::core walkvio::io walkvio::imu walkvio::vision walkvio::legs
    walkvio::estimator nlohmann_json::nlohmann_json ${OpenCV_LIBS} Threads::Threads
  PRIVATE_DEPS yaml-cpp)
