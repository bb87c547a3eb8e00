estimator:
  window_size: 10
  solver: {max_num_iterations: 8, max_solver_time_s: 0.04}
  failure: {enabled: true, lost_frames: 10}
tracker: {max_cnt: 150, flow_back: true}
legs:
  loss: cauchy
  contact: {source: flags, force_on_N: 12.0}
