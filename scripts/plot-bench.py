#!/usr/bin/env python3
"""Plots of `phongdiff bench` (docs/performance.md), drawn with matplotlib from bench.json.

    plot-bench.py BENCH.json OUTDIR

speed_vs_error.png: per matrix case, median frame time (log) against PSNR vs the oracle,
the Pareto front (no other row both faster and more accurate) joined and marked.
scaling_triangles.png / scaling_pixels.png: frame time against triangles / pixels (log-log)
per renderer, with the line of linear growth through the largest point. A plot without
data (no --scaling, no compared row) is not written.
Exit 3 when matplotlib is missing, 2 on a bad argument.
"""
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("plot-bench.py: matplotlib is missing (Debian: apt-get install python3-matplotlib)",
          file=sys.stderr)
    sys.exit(3)


def ok_rows(case):
    return [r for r in case["rows"] if "error" not in r]


def pareto(points):
    """Points (time, psnr, label) not dominated: nothing faster is at least as accurate."""
    front, best = [], -math.inf
    for p in sorted(points, key=lambda p: (p[0], -p[1])):
        if p[1] > best:
            front.append(p)
            best = p[1]
    return front


def style_of(labels):
    """One colour and marker per row label, the same in every panel (one legend)."""
    colours = plt.get_cmap("tab10").colors
    styles = {}
    for i, label in enumerate(labels):
        marker = "s" if label.startswith("gl") else ("X" if "(course)" in label else "o")
        styles[label] = (colours[i % len(colours)], marker)
    return styles


def speed_vs_error(cases, path):
    matrix = [c for c in cases if c["group"] == "matrix"]
    panels = []
    for c in matrix:
        pts = [(r["times"]["median_ms"], r["vs_oracle"]["psnr_db"], r["label"])
               for r in ok_rows(c)
               if r.get("vs_oracle") and r["vs_oracle"]["psnr_db"] is not None]
        if pts:
            panels.append((c, pts))
    if not panels:
        return False
    labels = []
    for _, pts in panels:
        labels += [p[2] for p in pts if p[2] not in labels]
    styles = style_of(labels)
    cols = min(2, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 4.6 * rows + 1.2), squeeze=False)
    for ax, (c, pts) in zip(axes.flat, panels):
        for t, q, label in pts:
            colour, marker = styles[label]
            ax.scatter(t, q, color=colour, marker=marker, s=55, zorder=3, label=label)
        front = pareto(pts)
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1, zorder=2,
                label="Pareto front")
        ax.scatter([p[0] for p in front], [p[1] for p in front], s=170, facecolors="none",
                   edgecolors="k", zorder=4)
        ax.set_xscale("log")
        ax.margins(x=0.15, y=0.12)
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel("PSNR vs the double oracle (dB)")
        ax.set_title(f'{c["name"]}, {c["shading"]} ({c["triangles"]} triangles, '
                     f'{c["width"]}x{c["height"]})', fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    handles = {}
    for ax in axes.flat:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    fig.legend(handles.values(), handles.keys(), loc="lower center", ncol=4, fontsize=8,
               frameon=False)
    fig.suptitle("phongdiff bench: speed against error (up and left is better; "
                 "circled: the Pareto front)")
    fig.tight_layout(rect=(0, 0.09 if rows > 1 else 0.16, 1, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def scaling(cases, group, key, xlabel, path):
    sweep = [c for c in cases if c["group"] == group]
    series = {}
    for c in sweep:
        for r in ok_rows(c):
            series.setdefault(r["label"], []).append((c[key], r["times"]["median_ms"]))
    if not series:
        return False
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for label, pts in sorted(series.items()):
        pts.sort()
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        line, = ax.plot(xs, ys, "o-", label=label)
        ax.plot(xs, [ys[-1] * x / xs[-1] for x in xs], ":", color=line.get_color(),
                label=f"{label}: linear growth")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("median frame time (ms)")
    c0 = sweep[0]
    fixed = (f'at {c0["width"]}x{c0["height"]}' if group == "triangles"
             else f'{c0["triangles"]} triangles')
    ax.set_title(f"phongdiff bench: frame time against {xlabel.split(' ')[0]} ({fixed})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def main(argv):
    if len(argv) != 3:
        print("usage: plot-bench.py BENCH.json OUTDIR", file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        cases = json.load(f)["cases"]
    out = argv[2]
    speed_vs_error(cases, os.path.join(out, "speed_vs_error.png"))
    scaling(cases, "triangles", "triangles", "triangles", os.path.join(out, "scaling_triangles.png"))
    scaling(cases, "pixels", "pixels", "pixels (width x height)",
            os.path.join(out, "scaling_pixels.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
