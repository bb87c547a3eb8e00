estimator:
  window_size: ~
  solver: {max_num_iterations: null, max_solver_time_s: 0.04}
tracker: ~
legs:
  weight: ~
  loss: null
  contact: {source: ~, force_on_N:}
