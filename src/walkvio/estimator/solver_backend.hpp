#pragma once
// Which solver optimizes the sliding window (estimator.solver.backend), apart from
// window_solver.hpp so that the options and their parsers do not include Ceres.

namespace walkvio::estimator {

enum class WindowSolverBackend {
  kOwn,    ///< window_solver.hpp's dogleg with the landmark Schur complement
  kCeres,  ///< Ceres (DENSE_SCHUR, DOGLEG, landmarks eliminated first); needed for bounds
};

}  // namespace walkvio::estimator
