%YAML:1.0
sensor_type: camera
T_BS:
  cols: 4
  : [752, 480]
camera_model: pinhole
irate_hzcs: 0.01, 0, 0, 0, 1]
rate_hz: 20
resolution: [752, 480]
camera_model: pinhole
intrinsics: [458.6, 457.3, 367.2, 248.4]
dist
