# Large walking motion: a trot as a nonlinear MPC walks it: the single rigid
# body model lets the body roll, pitch, heave and sway with the gait, every touchdown sends a shock
# through the body, and stride timing and amplitudes vary from stride to stride.
# Keys: src/walkvio/sim/motion_profile_yaml.hpp; equations: src/walkvio/sim/motion_profile.hpp.
name: large
gait:
  stance_s: 0.38            # per leg
  swing_s: 0.32             # stride 0.70 s
  swing_height_m: 0.10
  timing_jitter: 0.03       # 1 sigma, relative, per stride
stance:
  base_height_m: 0.48
  foot_forward_offset_m: 0.0
  foot_lateral_offset_m: 0.0
  knee_angle_signs: [-1, -1, 1, 1]   # LF RF LH RH: ANYmal's front knees bend back, hind forward
  load_ramp_s: 0.03
wobble:
  roll_amplitude_deg: 2.5
  pitch_amplitude_deg: 1.5
  yaw_amplitude_deg: 1.0
  heave_amplitude_m: 0.012
  sway_amplitude_m: 0.015
  surge_amplitude_m: 0.006
  amplitude_jitter: 0.15
shock:
  accel_m_s2: 4.0
  angular_rate_deg_s: 8.0
  frequency_hz: 28
  decay_s: 0.025            # ringing gone (e^-4) within 0.1 s
  jitter: 0.2
mass_kg: 50.0               # ANYmal C
