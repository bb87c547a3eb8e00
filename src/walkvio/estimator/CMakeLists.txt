find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
walkvio_add_library(estimator
  SOURCES
    manifolds/pose_manifold.cpp
    factors/imu_factor.cpp
    factors/reprojection_factor.cpp
    factors/marginalization.cpp
    factors/leg_factor.cpp
    factors/robust_loss.cpp
    adaptive_weight.cpp
    jacobian_check.cpp
    feature_manager.cpp
    initialization.cpp
    window_solver.cpp
    sliding_window.cpp
    frame_prediction.cpp
    window_initialization.cpp
    reprojection_terms.cpp
    leg_terms.cpp
    window_problem.cpp
    failure_handling.cpp
    window_marginalization.cpp
    imu_propagation.cpp
    estimator.cpp
  PUBLIC_DEPS walkvio::core walkvio::imu walkvio::vision walkvio::legs Ceres::ceres
  PRIVATE_DEPS ${OpenCV_LIBS})
