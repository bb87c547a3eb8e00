# Estimator settings for accuracy comparisons (`walkvio bench --config config/bench_deterministic.yaml`):
# the defaults, but the solver is bound by its iteration count only (5), not by wall time, so a
# run gives the same trajectory whatever else the machine is doing and the modes' differences are
# not drowned in load-dependent early stops. Per-frame times are still measured.
estimator:
  solver:
    max_solver_time_s: 10.0
