find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
walkvio_add_library(io
  SOURCES
    text_table.cpp
    trajectory_io.cpp
    imu_csv.cpp
    camera_yaml.cpp
    opencv_yaml.cpp
    yaml_reader.cpp
    euroc_images.cpp
    robot_config_yaml.cpp
    motion_profile_yaml.cpp
    sim_config_yaml.cpp
    dataset_writer.cpp
    dataset_writer_settings.cpp
    estimator_config.cpp
    leg_data.cpp
    run_dataset.cpp
    frame_prefetcher.cpp
  PUBLIC_DEPS walkvio::core walkvio::imu walkvio::legs walkvio::sim walkvio::vision walkvio::estimator
  PRIVATE_DEPS yaml-cpp ${OpenCV_LIBS})
