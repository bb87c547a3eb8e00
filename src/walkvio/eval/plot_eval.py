"""Plots for `walkvio eval --plots` and `walkvio bench` (matplotlib, Agg backend).

Usage: python3 - DATA.json OUT_DIR   (the script text arrives on stdin)
DATA.json: {"ground_truth": {"x": [...], "y": [...]},
            "estimates": [{"label": str, "x": [...], "y": [...],
                           "relative": [{"distance_m": d, "trans_m": [...]}]}],
            "title": str}
Writes OUT_DIR/trajectories_top.png and OUT_DIR/relative_errors.png.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
          "#7f7f7f", "#bcbd22", "#17becf"]


def top_view(data, out_dir):
    fig, ax = plt.subplots(figsize=(6.4, 6.0), dpi=150)
    gt = data["ground_truth"]
    ax.plot(gt["x"], gt["y"], color="black", lw=1.6, label="ground truth")
    for i, est in enumerate(data["estimates"]):
        ax.plot(est["x"], est["y"], color=COLORS[i % len(COLORS)], lw=1.0, label=est["label"])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(data.get("title", "") + " top view (aligned)", fontsize=10)
    fig.tight_layout()
    path = os.path.join(out_dir, "trajectories_top.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def relative_boxplots(data, out_dir):
    estimates = data["estimates"]
    distances = [r["distance_m"] for r in estimates[0]["relative"]] if estimates else []
    fig, ax = plt.subplots(figsize=(7.2, 4.0), dpi=150)
    n = max(len(estimates), 1)
    width = 0.8 / n
    handles = []
    for i, est in enumerate(estimates):
        series = [r["trans_m"] for r in est["relative"]]
        positions = [k + (i - (n - 1) / 2.0) * width for k in range(len(series))]
        keep = [(p, s) for p, s in zip(positions, series) if len(s) > 0]
        if not keep:
            continue
        color = COLORS[i % len(COLORS)]
        bp = ax.boxplot([s for _, s in keep], positions=[p for p, _ in keep], widths=width * 0.9,
                        patch_artist=True, showfliers=False)
        for box in bp["boxes"]:
            box.set(facecolor=color, alpha=0.55, edgecolor=color)
        for key in ("whiskers", "caps", "medians"):
            for line in bp[key]:
                line.set(color=color)
        handles.append((bp["boxes"][0], est["label"]))
    ax.set_xticks(range(len(distances)))
    ax.set_xticklabels(["%.2f" % d for d in distances])
    ax.set_xlabel("distance traveled [m]")
    ax.set_ylabel("translation error [m]")
    ax.grid(True, axis="y", lw=0.4, alpha=0.5)
    if handles:
        ax.legend([h for h, _ in handles], [l for _, l in handles], fontsize=8, loc="upper left")
    ax.set_title(data.get("title", "") + " relative translation error", fontsize=10)
    fig.tight_layout()
    path = os.path.join(out_dir, "relative_errors.png")
    fig.savefig(path)
    plt.close(fig)
    return path


def main():
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out_dir = sys.argv[2]
    print(top_view(data, out_dir))
    print(relative_boxplots(data, out_dir))


main()
