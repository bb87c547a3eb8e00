T_body_base:
  rows: 4
  cols: 4
  data: [1, 0, 0, 0.1, 0, 1, 0, 0, 0, 0, 1, -0.05, 0, 0, 0, 1]
