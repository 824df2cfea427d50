#!/usr/bin/python3
"""Error over frames for `weave compare --frames`: reads its results.csv and draws, per scene
and filter, the RMSE and the low-pass RMSE of every sequence (pattern, variation of its samples,
temporal mode) against the frames accumulated (left) and against the proposed hardware's
coverage tests per pixel summed over those frames (right), log-log. Colour by pattern and
variation, line style by temporal mode.

Usage: plot_temporal.py --csv results.csv --out error_vs_frames.png [--title TEXT]
Needs matplotlib (Debian: python3-matplotlib); weave compare runs it with /usr/bin/python3.
"""
import sys
from collections import defaultdict

import matplotlib

from plot_common import parse_args, read_rows

matplotlib.use("Agg")  # no display: the plot is a file
import matplotlib.pyplot as plt  # noqa: E402

STYLES = {"none": ":", "mean": "-", "ema": "--"}


NEEDED = {"scene", "pattern", "backend", "filter", "spp", "width", "height", "rmse",
              "lowpass_rmse", "frames", "temporal", "temporal_parameter", "variation",
              "hw_accumulated_coverage_tests"}


def main():
    args = parse_args(__doc__)
    rows = read_rows(args.csv, NEEDED)
    panels = sorted({(r["scene"], r["filter"]) for r in rows}) or [("", "")]
    lines = defaultdict(list)
    for r in rows:
        key = (r["scene"], r["filter"], r["pattern"], r["backend"], r["variation"], r["temporal"],
               r["temporal_parameter"])
        lines[key].append(r)
    colour_keys = sorted({(k[2], k[4]) for k in lines})
    colours = {c: f"C{i % 10}" for i, c in enumerate(colour_keys)}

    fig, axes = plt.subplots(2 * len(panels), 2, figsize=(13, 5 * 2 * len(panels)), squeeze=False)
    for p, (scene, filt) in enumerate(panels):
        for m, (metric, name) in enumerate((("rmse", "RMSE"), ("lowpass_rmse", "low-pass RMSE"))):
            for c, xname in enumerate(("frames", "cost")):
                ax = axes[2 * p + m][c]
                for key, points in sorted(lines.items()):
                    if key[:2] != (scene, filt):
                        continue
                    points = sorted(points, key=lambda r: int(r["frames"]))
                    if xname == "frames":
                        xs = [int(r["frames"]) for r in points]
                    else:
                        xs = [float(r["hw_accumulated_coverage_tests"]) /
                              (float(r["width"]) * float(r["height"])) for r in points]
                    ys = [float(r[metric]) for r in points]
                    label = f"{key[2]} {key[4]} {key[5]}{key[6]}"
                    ax.plot(xs, ys, STYLES.get(key[5], "-"), marker="o", markersize=3,
                            color=colours[(key[2], key[4])], label=label)
                ax.set_xscale("log", base=2)
                ax.set_yscale("log")
                ax.set_xlabel("frames accumulated" if xname == "frames"
                              else "coverage tests per pixel, summed over the frames")
                ax.set_ylabel(name)
                ax.set_title(f"{scene}, {filt}: {name}")
                ax.grid(True, which="both", alpha=0.3)
                if c == 1 and m == 0:
                    ax.legend(fontsize=6, ncol=2)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    return 0


if __name__ == "__main__":
    sys.exit(main())
