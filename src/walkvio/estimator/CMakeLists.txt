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
    estimator.cpp
    estimator_legs.cpp
  PUBLIC_DEPS walkvio::core walkvio::imu walkvio::vision walkvio::legs Ceres::ceres
  PRIVATE_DEPS ${OpenCV_LIBS})
