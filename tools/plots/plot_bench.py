#!/usr/bin/env python3
"""Figures of `walkvio bench` (matplotlib, Agg backend).

Usage: python3 tools/plots/plot_bench.py BENCH/figures/plot_data.json BENCH/figures
PLOT_DATA.json (written by `walkvio bench --out BENCH`, src/walkvio/bench/figures.cpp):
  {"modes": [str],
   "sequences": [{"name": str, "seed": int, "gt": {"x": [], "y": []},
                  "top": [{"mode": str, "x": [], "y": [], "rmse_m": float}],
                  "relative": [{"mode": str, "distances_m": [d], "trans_m": [[e, ...] per d]}]}],
   "gamma": [{"path": str, "motion": str, "seed": int, "t_s": [], "eigenvalues": [[l1, l2, l3]]}]}
Writes OUT_DIR/top_<name>.png, relerr_<name>.png per sequence, top_all.png and, when "gamma" is
not empty, gamma_eigenvalues.png; prints each path.
"""
import argparse
import json
import math
import os

plt = None  # matplotlib.pyplot, imported by main() so that --help needs no matplotlib


def load_pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


MODE_COLORS = {"vio": "#1f77b4", "vio-leg": "#ff7f0e", "walk-vio": "#d62728",
               "leg-inertial": "#2ca02c"}
EIG_COLORS = ["#7f7f7f", "#1f77b4", "#d62728"]
# Eigenpair k is the one whose eigenvector is closest to body axis k (adaptive_weight.hpp).
EIG_LABELS = ["lambda_1 (body x)", "lambda_2 (body y)", "lambda_3 (body z)"]


def color(mode):
    return MODE_COLORS.get(mode, "#9467bd")


def draw_top(ax, seq, legend=True):
    ax.plot(seq["gt"]["x"], seq["gt"]["y"], color="black", lw=1.4, label="ground truth")
    for est in seq["top"]:
        ax.plot(est["x"], est["y"], color=color(est["mode"]), lw=0.9,
                label="%s (RMSE %.3f m)" % (est["mode"], est["rmse_m"]))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4, alpha=0.5)
    if legend:
        ax.legend(loc="best", fontsize=7)
    ax.set_title("%s, seed %d" % (seq["name"], seq["seed"]), fontsize=9)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print(path)


def top_views(data, out_dir):
    for seq in data["sequences"]:
        fig, ax = plt.subplots(figsize=(6.0, 5.6), dpi=130)
        draw_top(ax, seq)
        save(fig, out_dir, "top_%s.png" % seq["name"])
    seqs = data["sequences"]
    cols = min(3, max(1, len(seqs)))
    rows = int(math.ceil(len(seqs) / float(cols)))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.0 * rows), dpi=110, squeeze=False)
    for i, seq in enumerate(seqs):
        draw_top(axes[i // cols][i % cols], seq, legend=(i == 0))
    for j in range(len(seqs), rows * cols):
        axes[j // cols][j % cols].axis("off")
    save(fig, out_dir, "top_all.png")


def relative_boxplots(data, out_dir):
    for seq in data["sequences"]:
        series = seq["relative"]
        fig, ax = plt.subplots(figsize=(7.2, 4.0), dpi=130)
        n = max(len(series), 1)
        width = 0.8 / n
        handles = []
        n_dist = max([len(s["trans_m"]) for s in series] + [0])
        for i, s in enumerate(series):
            keep = [(k + (i - (n - 1) / 2.0) * width, e) for k, e in enumerate(s["trans_m"]) if e]
            if not keep:
                continue
            c = color(s["mode"])
            bp = ax.boxplot([e for _, e in keep], positions=[p for p, _ in keep],
                            widths=width * 0.9, patch_artist=True, showfliers=False)
            for box in bp["boxes"]:
                box.set(facecolor=c, alpha=0.55, edgecolor=c)
            for key in ("whiskers", "caps", "medians"):
                for line in bp[key]:
                    line.set(color=c)
            handles.append((bp["boxes"][0], s["mode"]))
        labels = []
        for k in range(n_dist):
            ds = [s["distances_m"][k] for s in series if k < len(s["distances_m"])]
            labels.append("%.2f" % (sum(ds) / len(ds)) if ds else "")
        ax.set_xticks(range(n_dist))
        ax.set_xticklabels(labels)
        ax.set_xlim(-0.6, max(n_dist, 1) - 0.4)
        ax.set_xlabel("distance traveled [m]")
        ax.set_ylabel("translation error [m]")
        ax.grid(True, axis="y", lw=0.4, alpha=0.5)
        if handles:
            ax.legend([h for h, _ in handles], [l for _, l in handles], fontsize=8, loc="upper left")
        ax.set_title("%s: relative translation error (all seeds)" % seq["name"], fontsize=9)
        save(fig, out_dir, "relerr_%s.png" % seq["name"])


def gamma_eigenvalues(data, out_dir):
    runs = data["gamma"]
    if not runs:
        return
    paths = []
    for r in runs:
        if r["path"] not in paths:
            paths.append(r["path"])
    motions = [m for m in ("small", "large") if any(r["motion"] == m for r in runs)]
    motions += sorted(set(r["motion"] for r in runs) - set(motions))
    fig, axes = plt.subplots(len(motions), len(paths), figsize=(max(6.4, 4.6 * len(paths)), 2.8 * len(motions)),
                             dpi=110, squeeze=False, sharey=True)
    for r in runs:
        ax = axes[motions.index(r["motion"])][paths.index(r["path"])]
        for k in range(3):
            ax.plot(r["t_s"], [e[k] for e in r["eigenvalues"]], color=EIG_COLORS[k], lw=0.8,
                    label=EIG_LABELS[k])
        ax.set_yscale("log")
        ax.grid(True, lw=0.4, alpha=0.5)
        ax.set_title("%s, %s motion, seed %d" % (r["path"], r["motion"], r["seed"]), fontsize=9)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("scaled eigenvalue")
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle("walk-vio: eigenvalues of Gamma^2 (Lambda / lambda_ref, clamped)", fontsize=10)
    save(fig, out_dir, "gamma_eigenvalues.png")


def main():
    parser = argparse.ArgumentParser(
        description="Draw the figures of `walkvio bench --out BENCH`: top_<sequence>.png, "
                    "relerr_<sequence>.png, top_all.png and gamma_eigenvalues.png.")
    parser.add_argument("plot_data", help="BENCH/figures/plot_data.json written by walkvio bench")
    parser.add_argument("out_dir", help="folder the PNGs are written into (BENCH/figures for "
                                        "table.md's links; created if missing)")
    args = parser.parse_args()
    global plt
    plt = load_pyplot()
    with open(args.plot_data) as f:
        data = json.load(f)
    os.makedirs(args.out_dir, exist_ok=True)
    top_views(data, args.out_dir)
    relative_boxplots(data, args.out_dir)
    gamma_eigenvalues(data, args.out_dir)


if __name__ == "__main__":
    main()
