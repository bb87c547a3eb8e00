# Small walking motion: a trot as the Champ controller walks it. Champ holds a
# constant body pose command, so the body barely wobbles and the gait timing never varies.
# Keys: src/walkvio/sim/motion_profile_yaml.hpp; equations: src/walkvio/sim/motion_profile.hpp.
name: small
gait:
  stance_s: 0.30            # per leg
  swing_s: 0.25             # stride 0.55 s: a diagonal pair touches down every 0.275 s
  swing_height_m: 0.06      # apex of the Bezier swing curve
  timing_jitter: 0.0        # 1 sigma, relative, per stride
stance:
  base_height_m: 0.50       # URDF base above the ground
  foot_forward_offset_m: 0.0
  foot_lateral_offset_m: 0.0
  knee_angle_signs: [-1, -1, 1, 1]   # LF RF LH RH: ANYmal's front knees bend back, hind forward
  load_ramp_s: 0.02         # foot load ramps in/out at touchdown/liftoff
wobble:
  roll_amplitude_deg: 0.3
  pitch_amplitude_deg: 0.2
  yaw_amplitude_deg: 0.2
  heave_amplitude_m: 0.002
  sway_amplitude_m: 0.002
  surge_amplitude_m: 0.001
  amplitude_jitter: 0.05    # 1 sigma, relative, per stride
shock:
  accel_m_s2: 0.8           # peak vertical acceleration per pair touchdown
  angular_rate_deg_s: 1.0   # peak roll/pitch rate per touchdown (1 sigma of the random axis mix)
  frequency_hz: 35          # ringing
  decay_s: 0.015            # time constant
  jitter: 0.1               # 1 sigma, relative, per touchdown
mass_kg: 50.0               # ANYmal C
