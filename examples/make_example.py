"""Makes the example trajectory pair in this folder (run with /usr/bin/python3 and numpy).

ground_truth.csv: a 40 s walk on a 3.8 m circle at 0.4 m/s with a 1 cm, 2 Hz body heave, as a EuRoC
                  ground-truth CSV at 100 Hz (17 columns, ns stamps, w-first quaternion).
estimate.tum:     a 20 Hz TUM estimate of it in another world frame (rotated 30 deg about z, shifted),
                  with a yaw drift of 0.5 deg/min, 0.4 % scale error and 5 mm white position noise.
Synthetic, seeded: it exists so `walkvio eval` has an input before any dataset is generated.
"""
import numpy as np

rng = np.random.default_rng(7)
t0_ns = 1_000_000_000
radius, speed, duration = 3.8, 0.4, 40.0


def body(t):
    a = speed * t / radius
    p = np.stack([radius * np.cos(a), radius * np.sin(a), 0.5 + 0.01 * np.sin(2 * np.pi * 2.0 * t)], -1)
    yaw = a + np.pi / 2
    return p, yaw


with open("ground_truth.csv", "w") as f:
    f.write("#timestamp [ns], p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], "
            "q_RS_z [], v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], "
            "b_w_RS_S_y [rad s^-1], b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], "
            "b_a_RS_S_z [m s^-2]\n")
    for k in range(int(duration * 100) + 1):
        t = k / 100.0
        p, yaw = body(t)
        v = speed * np.array([-np.sin(speed * t / radius), np.cos(speed * t / radius), 0.0])
        f.write("%d,%.9f,%.9f,%.9f,%.12f,0,0,%.12f,%.9f,%.9f,%.9f,0,0,0,0,0,0\n" % (
            t0_ns + k * 10_000_000, p[0], p[1], p[2], np.cos(yaw / 2), np.sin(yaw / 2), v[0], v[1], v[2]))

frame_yaw = np.deg2rad(30.0)
Rf = np.array([[np.cos(frame_yaw), -np.sin(frame_yaw), 0], [np.sin(frame_yaw), np.cos(frame_yaw), 0], [0, 0, 1]])
shift = np.array([2.0, -1.0, 0.3])
with open("estimate.tum", "w") as f:
    f.write("# timestamp[s] tx ty tz qx qy qz qw\n")
    for k in range(int(duration * 20) + 1):
        t = k / 20.0
        p, yaw = body(t)
        drift = np.deg2rad(0.5 / 60.0) * t
        Rd = np.array([[np.cos(drift), -np.sin(drift), 0], [np.sin(drift), np.cos(drift), 0], [0, 0, 1]])
        p_est = Rf @ (1.004 * (Rd @ (p - body(0.0)[0]))) + shift + rng.normal(0.0, 0.005, 3)
        yaw_est = yaw + drift + frame_yaw
        f.write("%d.%09d %.9f %.9f %.9f 0 0 %.12f %.12f\n" % (
            (t0_ns + k * 50_000_000) // 1_000_000_000, (t0_ns + k * 50_000_000) % 1_000_000_000,
            p_est[0], p_est[1], p_est[2], np.sin(yaw_est / 2), np.cos(yaw_est / 2)))
