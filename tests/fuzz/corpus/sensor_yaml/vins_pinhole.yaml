%YAML:1.0
model_type: PINHOLE
camera_name: camera
image_width: 752
image_height: 480
distortion_parameters:
   k1: -2.9e-01
   k2: 8.1e-02
   p1: 5.3e-05
   p2: -1.6e-04
projection_parameters:
   fx: 4.6e+02
   fy: 4.5e+02
   cx: 3.6e+02
   cy: 2.5e+02
