%YAML:1.0
model_type: KANNALA_BRANDT
camera_name: camera
image_width: 640
image_height: 480
projection_parameters:
   k2: 0.01
   k3: -0.002
   k4: 0.0003
   k5: 0.0
   mu: 300.0
   mv: 300.0
   u0: 320.0
   v0: 240.0
