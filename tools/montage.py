#!/usr/bin/python3
"""Puts PNG renders side by side, each titled, with a nearest-neighbour zoom of one region
below, so that aliasing (moire, jaggies) and noise can be compared at a glance.

usage: tools/montage.py OUT.png TITLE=IMAGE.png [TITLE=IMAGE.png ...] [--zoom x,y,w,h]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    zoom = None
    panels = []
    args = argv[1:]
    if "--zoom" in args:
        i = args.index("--zoom")
        zoom = [int(v) for v in args[i + 1].split(",")]
        del args[i:i + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    out = args[0]
    for item in args[1:]:
        title, _, path = item.partition("=")
        panels.append((title, mpimg.imread(path)))
    rows = 2 if zoom else 1
    fig, axes = plt.subplots(rows, len(panels), figsize=(4 * len(panels), 4 * rows), squeeze=False)
    for column, (title, image) in enumerate(panels):
        axes[0][column].imshow(image, interpolation="nearest")
        axes[0][column].set_title(title, fontsize=10)
        if zoom:
            x, y, w, h = zoom
            axes[0][column].add_patch(plt.Rectangle((x, y), w, h, fill=False, color="red"))
            axes[1][column].imshow(image[y:y + h, x:x + w], interpolation="nearest")
            axes[1][column].set_title("zoom %dx%d at (%d, %d)" % (w, h, x, y), fontsize=9)
        for row in range(rows):
            axes[row][column].set_xticks([])
            axes[row][column].set_yticks([])
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    main(sys.argv)
