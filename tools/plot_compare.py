#!/usr/bin/python3
"""Error against time for `weave compare`: reads its results.csv and draws, log-log, the
RMSE and the low-pass RMSE of every row against its GPU time (total_ms), one line per
scheme / backend / filter through its spp values (labelled at each point). Volume rows
(a non-zero `planes` column) are one line per scheme / backend / filter / framebuffer through
their plane counts instead (labelled "<planes>p"): more planes cost more time.

A study's rows (several scenes in the `scene` column) get one line per scene and
scheme, and rows of scheme "table" one line per table (the `pattern` column).

Usage: plot_compare.py --csv results.csv --out error_vs_time.png [--title TEXT]
Needs matplotlib (Debian: python3-matplotlib); weave compare runs it with /usr/bin/python3.
"""
import sys

import matplotlib

from plot_common import parse_args, read_rows

matplotlib.use("Agg")  # no display: the plot is a file
import matplotlib.pyplot as plt  # noqa: E402


NEEDED = {"scheme", "backend", "filter", "spp", "total_ms", "rmse", "lowpass_rmse"}


def main():
    args = parse_args(__doc__)
    rows = read_rows(args.csv, NEEDED)
    if not rows:
        sys.exit(f"plot_compare.py: {args.csv} has no rows to plot")

    def planes(row):
        return int(row.get("planes") or 0)

    # A study (several scenes) draws one line per scene too, and each table of its own
    # ("table" rows hold many tables).
    scenes = sorted({row["scene"] for row in rows})
    lines = {}
    for row in rows:
        scheme = row["scheme"] if row["scheme"] != "table" else row["pattern"]
        if len(scenes) > 1:
            scheme = f"{row['scene']}: {scheme}"
        key = (scheme, row["backend"], row["filter"], row.get("framebuffer") or "")
        lines.setdefault(key, []).append(row)
    filters = sorted({key[2] for key in lines})
    volume = any(planes(r) > 0 for r in rows)

    fig, axes = plt.subplots(1, 2, figsize=(13, 5.5))
    for ax, column, name in ((axes[0], "rmse", "RMSE"),
                             (axes[1], "lowpass_rmse", "low-pass RMSE (Gaussian sigma 1.5 px)")):
        for (scheme, backend, filt, framebuffer), points in sorted(lines.items()):
            points = sorted(points, key=lambda r: (planes(r), int(r["spp"])))
            times = [max(float(r["total_ms"]), 1e-3) for r in points]
            errors = [max(float(r[column]), 1e-9) for r in points]
            label = f"{scheme} / {backend}" + (f" / {filt}" if len(filters) > 1 else "")
            if framebuffer:
                label += f" / {framebuffer}"
            line, = ax.plot(times, errors, marker="o", label=label)
            if column == "rmse" and "rmse_std" in points[0]:
                spread = [float(r["rmse_std"]) for r in points]
                if any(s > 0 for s in spread):
                    ax.errorbar(times, errors, yerr=spread, fmt="none", ecolor=line.get_color())
            for t, e, r in zip(times, errors, points):
                text = f"{planes(r)}p" if planes(r) > 0 else r["spp"]
                ax.annotate(text, (t, e), textcoords="offset points", xytext=(4, 3),
                            fontsize=7, color=line.get_color())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("GPU time per frame, ms (median; labels: "
                      + ("planes" if volume else "spp") + ")")
        ax.set_ylabel(name)
        ax.grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=8, loc="best")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
