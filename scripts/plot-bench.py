#!/usr/bin/env python3
"""Plots of `phongdiff bench` (docs/performance.md), drawn with matplotlib from bench.json.

    plot-bench.py BENCH.json OUTDIR

speed_vs_error.png: per matrix case, median frame time (log) against PSNR vs the oracle,
the Pareto front (no other row both faster and more accurate) joined and marked.
scaling_triangles.png / scaling_pixels.png: frame time against triangles / pixels (log-log)
per renderer, with the line of linear growth through the first point. A plot without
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
    cols = min(2, len(panels))
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(7.5 * cols, 5.2 * rows), squeeze=False)
    for ax, (c, pts) in zip(axes.flat, panels):
        for t, q, label in pts:
            marker = "s" if "gl" in label else ("x" if "seed" in label else "o")
            ax.scatter(t, q, marker=marker, s=40, zorder=3)
            ax.annotate(label, (t, q), textcoords="offset points", xytext=(5, 4), fontsize=7)
        front = pareto(pts)
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1, zorder=2,
                label="Pareto front")
        ax.scatter([p[0] for p in front], [p[1] for p in front], s=140, facecolors="none",
                   edgecolors="k", zorder=4)
        ax.set_xscale("log")
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel("PSNR vs the double oracle (dB)")
        ax.set_title(f'{c["name"]}, {c["shading"]} ({c["triangles"]} tris, '
                     f'{c["width"]}x{c["height"]})', fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle("phongdiff bench: speed against error (up and left is better)")
    fig.tight_layout()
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
        ax.plot(xs, [ys[0] * x / xs[0] for x in xs], ":", color=line.get_color(),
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
