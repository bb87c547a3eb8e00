name: small
gait: {stance_s: 0.30, swing_s: ~, swing_height_m: 0.06, timing_jitter: null}
stance: ~
wobble:
shock: {accel_m_s2: 2, angular_rate_deg_s: 5, frequency_hz: 3, decay_s: 0.02, jitter: 0.1}
mass_kg: ~
