# Visual front end: camera models, KLT tracker, stereo matching, feature motion.
find_package(OpenCV REQUIRED COMPONENTS core imgproc video calib3d)

walkvio_add_library(vision
  SOURCES
    camera_model.cpp
    stereo_geometry.cpp
    frame_features.cpp
    image_input.cpp
    corner_strength.cpp
    feature_detection.cpp
    klt_tracking.cpp
    outlier_rejection.cpp
    feature_tracker.cpp
    debug_draw.cpp
  PUBLIC_DEPS walkvio::core Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE_DEPS opencv_video opencv_calib3d)
# sqrt without errno lets the compiler vectorise the eigenvalue loop; the values are unchanged.
set_source_files_properties(corner_strength.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
