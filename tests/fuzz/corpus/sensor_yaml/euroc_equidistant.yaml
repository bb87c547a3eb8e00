T_BS: {cols: 4, rows: 4, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
resolution: [640, 480]
camera_model: pinhole
intrinsics: [300, 300, 320, 240]
distortion_model: equidistant
distortion_coefficients: [0.01, -0.002, 0.0003, 0.0]
