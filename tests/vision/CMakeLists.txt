find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

walkvio_add_test(test_vision
  SOURCES test_camera_model.cpp test_stereo_geometry.cpp test_tracker_synthetic.cpp
  DEPS walkvio::vision opencv_calib3d)
target_include_directories(test_vision PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Tracking accuracy against the renderer's ground truth (needs the sim module).
if(TARGET walkvio_sim)
  walkvio_add_test(test_vision_render
    SOURCES test_tracker_render.cpp
    DEPS walkvio::vision walkvio::sim)
  target_include_directories(test_vision_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()

# Tracking on the real EuRoC excerpt (its calibration read by odometry's camera_yaml).
if(TARGET walkvio_odometry)
  walkvio_add_test(test_vision_io
    SOURCES test_tracker_euroc.cpp
    DEPS walkvio::io walkvio::odometry walkvio::vision opencv_imgcodecs)
  target_include_directories(test_vision_io PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
