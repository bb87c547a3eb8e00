%YAML:1.0
max_cnt: ~
td: null
acc_n:
body_T_cam0: ~
body_T_cam1: !!opencv-matrix
   rows: ~
   cols: 4
   dt: d
   data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, ~]
min_dist: 20
