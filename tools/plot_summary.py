#!/usr/bin/python3
"""Error against hardware cost for a `weave compare` study: reads its summary.csv and draws,
per spp and filter, each table's geometric-mean low-pass RMSE ratio to the Accumulation Buffer
(over the scenes, linear) against the bits the hardware would store for it (hw_table_bits, log), one
marker per table, marker and colour by tile size, labelled with the table's name. The dashed
line at 1 is the Accumulation Buffer.

Usage: plot_summary.py --csv summary.csv --out error_vs_cost.png [--title TEXT]
Needs matplotlib (Debian: python3-matplotlib); weave compare runs it with /usr/bin/python3.
"""
import sys

import matplotlib

import plot_common
from plot_common import parse_args

matplotlib.use("Agg")  # no display: the plot is a file
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = "osD^v<>pPX*h"


NEEDED = {"pattern", "filter", "spp", "tile", "geomean_lowpass_ratio", "hw_table_bits"}


def read_rows(path):
    rows = plot_common.read_rows(path, NEEDED)
    return [r for r in rows if r["geomean_lowpass_ratio"] not in ("", "nan", "inf")]


def tile_area(tile):
    w, h = tile.split("x")
    return int(w) * int(h)


def main():
    args = parse_args(__doc__)
    rows = read_rows(args.csv)
    panels = sorted({(r["filter"], int(r["spp"])) for r in rows})
    if not panels:  # nothing has a baseline: an empty, labelled figure
        panels = [("", 0)]
    tiles = sorted({r["tile"] for r in rows}, key=tile_area)
    style = {t: (MARKERS[i % len(MARKERS)], f"C{i % 10}") for i, t in enumerate(tiles)}

    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 5), squeeze=False)
    for ax, (filt, spp) in zip(axes[0], panels):
        shown = set()
        for r in rows:
            if (r["filter"], int(r["spp"])) != (filt, spp):
                continue
            marker, colour = style[r["tile"]]
            x = max(float(r["hw_table_bits"]), 1.0)
            y = float(r["geomean_lowpass_ratio"])
            label = f"tile {r['tile']}" if r["tile"] not in shown else None
            shown.add(r["tile"])
            ax.scatter([x], [y], marker=marker, color=colour, s=50, label=label)
            ax.annotate(r["pattern"], (x, y), textcoords="offset points", xytext=(4, 4),
                        fontsize=7)
        ax.axhline(1.0, color="grey", linestyle="--", linewidth=1)
        ax.set_xscale("log")
        ax.set_xlabel("table storage (bits, log)")
        ax.set_ylabel("low-pass RMSE / Accumulation Buffer (geometric mean)")
        ax.set_title(f"{spp} spp, {filt}" if spp else "no table has a baseline")
        ax.grid(True, which="both", alpha=0.3)
        if shown:
            handles, labels = ax.get_legend_handles_labels()
            order = sorted(range(len(labels)), key=lambda i: tile_area(labels[i].split()[-1]))
            ax.legend([handles[i] for i in order], [labels[i] for i in order], fontsize=8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
