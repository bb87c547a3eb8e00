#!/usr/bin/env python3
"""Figures of `walkvio eval --plots DIR` (matplotlib, Agg backend).

Usage: python3 tools/plots/plot_eval.py DIR/plot_data.json OUT_DIR
PLOT_DATA.json (written by `walkvio eval --plots DIR`):
  {"ground_truth": {"x": [...], "y": [...]},
   "estimates": [{"label": str, "x": [...], "y": [...],
                  "relative": [{"distance_m": d, "trans_m": [...]}]}],
   "title": str}
Writes OUT_DIR/trajectories_top.png and OUT_DIR/relative_errors.png.
"""
import argparse
import json
import os

plt = None  # matplotlib.pyplot, imported by main() so that --help needs no matplotlib


def load_pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    return pyplot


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
    parser = argparse.ArgumentParser(
        description="Draw the figures of `walkvio eval --plots DIR`: trajectories_top.png (top "
                    "view of the aligned estimates against ground truth) and relative_errors.png "
                    "(relative translation error per sub-trajectory length).")
    parser.add_argument("plot_data", help="plot_data.json written by `walkvio eval --plots DIR`")
    parser.add_argument("out_dir", help="folder the PNGs are written into (created if missing)")
    args = parser.parse_args()
    global plt
    plt = load_pyplot()
    with open(args.plot_data) as f:
        data = json.load(f)
    os.makedirs(args.out_dir, exist_ok=True)
    print(top_view(data, args.out_dir))
    print(relative_boxplots(data, args.out_dir))


if __name__ == "__main__":
    main()
