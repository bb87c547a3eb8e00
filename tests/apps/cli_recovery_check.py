#!/usr/bin/env python3
"""Checks one camera-blackout run of cli_recovery.sh.

usage: cli_recovery_check.py GT_CSV EST_TUM STATS_JSON T0_S T1_S MAX_STEP_M

GT_CSV: the dataset's ground truth (EuRoC CSV, stamps in ns); EST_TUM: the estimate (TUM, s). [T0_S, T1_S]: the blackout.
Prints the largest step error: for consecutive estimated poses a, b,
    |(p_b - p_a)_est - R_align (p_b - p_a)_gt|
with R_align the yaw that best aligns the two trajectories' displacements. A vision re-attach that
jumps shows as a step error of the jump's size. Fails (exit 1) if it exceeds MAX_STEP_M, if no
frame in the blackout reports status leg_inertial, or if one well outside it does.
"""
import bisect
import json
import math
import sys


def read_euroc(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = line.split(',')
            rows.append((int(v[0]) * 1e-9, [float(x) for x in v[1:4]]))
    return rows


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append((v[0], v[1:4]))
    return rows


def interpolate(gt, t):
    stamps = [r[0] for r in gt]
    k = bisect.bisect_left(stamps, t)
    if k == 0 or k >= len(gt):
        return None
    (ta, pa), (tb, pb) = gt[k - 1], gt[k]
    w = (t - ta) / (tb - ta)
    return [pa[i] + w * (pb[i] - pa[i]) for i in range(3)]


def main(gt_path, est_path, stats_path, t0, t1, max_step):
    t0, t1, max_step = float(t0), float(t1), float(max_step)
    gt, est = read_euroc(gt_path), read_tum(est_path)
    steps = []  # (t_b, displacement est, displacement gt)
    for (ta, pa), (tb, pb) in zip(est, est[1:]):
        ga, gb = interpolate(gt, ta), interpolate(gt, tb)
        if ga is None or gb is None:
            continue
        steps.append((tb, [pb[i] - pa[i] for i in range(3)], [gb[i] - ga[i] for i in range(3)]))
    # Yaw aligning the gt displacements to the estimated ones (least squares in the xy plane).
    s = sum(e[1] * g[0] - e[0] * g[1] for _, e, g in steps)
    c = sum(e[0] * g[0] + e[1] * g[1] for _, e, g in steps)
    yaw = math.atan2(s, c)
    cy, sy = math.cos(yaw), math.sin(yaw)
    worst, worst_t = 0.0, 0.0
    for t, e, g in steps:
        rg = [cy * g[0] - sy * g[1], sy * g[0] + cy * g[1], g[2]]
        err = math.sqrt(sum((e[i] - rg[i]) ** 2 for i in range(3)))
        if err > worst:
            worst, worst_t = err, t
    with open(stats_path) as f:
        frames = json.load(f)['frames']
    fallback = [fr['t_ns'] * 1e-9 for fr in frames if fr['status'] == 'leg_inertial']
    ok = True
    print(f'largest step error {worst:.4f} m at t = {worst_t:.2f} s (bound {max_step} m); '
          f'{len(fallback)} leg_inertial frames', end='')
    if fallback:
        print(f' from {min(fallback):.2f} to {max(fallback):.2f} s')
    else:
        print()
    if worst > max_step:
        print(f'FAIL: step error {worst:.4f} m > {max_step} m')
        ok = False
    if not any(t0 <= t <= t1 + 0.5 for t in fallback):
        print('FAIL: no leg_inertial frame in the blackout')
        ok = False
    outside = [t for t in fallback if t < t0 or t > t1 + 1.0]
    if outside:
        print(f'FAIL: {len(outside)} leg_inertial frames outside the blackout, e.g. {outside[0]:.2f} s')
        ok = False
    return 0 if ok else 1


if __name__ == '__main__':
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
