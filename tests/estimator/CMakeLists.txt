walkvio_add_test(test_estimator
  SOURCES
    test_pose_manifold.cpp
    test_imu_factor.cpp
    test_reprojection_factor.cpp
    test_marginalization.cpp
    test_window_solver.cpp
    test_leg_factor.cpp
    test_adaptive_weight.cpp
    test_triangulation.cpp
  DEPS walkvio::estimator)
target_include_directories(test_estimator PRIVATE ${PROJECT_SOURCE_DIR}/tests/imu)

if(TARGET walkvio_eval)
  walkvio_add_test(test_estimator_synthetic
    SOURCES test_estimator_synthetic.cpp
    DEPS walkvio::estimator walkvio::eval COST 90)
  target_include_directories(test_estimator_synthetic PRIVATE ${PROJECT_SOURCE_DIR}/tests/imu)
endif()

if(TARGET walkvio_sim AND TARGET walkvio_odometry AND TARGET walkvio_eval)
  walkvio_add_test(test_estimator_generated
    SOURCES test_estimator_generated.cpp
    DEPS walkvio::estimator walkvio::sim walkvio::odometry walkvio::eval COST 120)
endif()

if(TARGET walkvio_sim AND TARGET walkvio_odometry AND TARGET walkvio_eval)
  walkvio_add_test(test_estimator_legs_generated
    SOURCES test_estimator_legs_generated.cpp
    DEPS walkvio::estimator walkvio::sim walkvio::odometry walkvio::eval COST 35)
endif()
