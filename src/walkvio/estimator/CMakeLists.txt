find_package(Ceres REQUIRED)
walkvio_add_library(estimator
  SOURCES
    manifolds/pose_manifold.cpp
    factors/imu_factor.cpp
    factors/reprojection_factor.cpp
    factors/marginalization.cpp
    jacobian_check.cpp
  PUBLIC_DEPS walkvio::core walkvio::imu Ceres::ceres)
