#!/usr/bin/env python3
"""The steel-sphere resolution series of tools/validate as N(>= m) plots.

    plot_fragment_series.py OUT.png SERIES.csv...

Each SERIES.csv (steel_sphere_series_<speed>_<10 x spacings across>.csv, written by
SteelSphereValidation.ResolutionSeries) holds the sphere's fragments of one run: mass_kg and
particles. Plotted per impact speed: the cumulative count N(>= m) of the pieces of two or more
particles (solid) and of all fragments, single particles included (dotted), one line per
resolution, with Grady's estimate of about 440 fragments for the 4.57 km/s experiment. A table
of the counts is printed.
"""
import os
import re
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    out, files = sys.argv[1], sys.argv[2:]
    runs = {}
    for path in files:
        match = re.search(r"_(\d+)_(\d+)\.csv$", os.path.basename(path))
        if not match:
            sys.exit(f"{path}: not a steel_sphere_series_<speed>_<across>.csv file")
        speed, across = int(match.group(1)), int(match.group(2)) / 10.0
        data = np.genfromtxt(path, delimiter=",", names=True, skip_header=1)  # after the title line
        runs.setdefault(speed, []).append((across, np.atleast_1d(data["mass_kg"]),
                                           np.atleast_1d(data["particles"])))
    fig, axes = plt.subplots(1, len(runs), figsize=(5.2 * len(runs), 4.2), squeeze=False)
    print("speed (m/s)  across  fragments  pieces (>= 2 particles)  largest (of the sphere)")
    for ax, speed in zip(axes[0], sorted(runs)):
        for across, mass, particles in sorted(runs[speed], key=lambda r: r[0]):
            total = mass.sum()
            pieces = np.sort(mass[particles > 1])[::-1]
            every = np.sort(mass)[::-1]
            line, = ax.loglog(pieces / total, np.arange(1, len(pieces) + 1), drawstyle="steps-post",
                              label=f"{across:g} across: {len(pieces)} pieces")
            ax.loglog(every / total, np.arange(1, len(every) + 1), ":", color=line.get_color(),
                      drawstyle="steps-post")
            print(f"{speed:11d}  {across:6.1f}  {len(mass):9d}  {len(pieces):23d}  "
                  f"{every[0] / total:.4f}")
        if speed == 4570:
            ax.axhline(440, color="k", lw=0.8, ls="--", label="Grady's estimate, 440")
        ax.set_xlabel("fragment mass / sphere mass")
        ax.set_ylabel("N(>= m)")
        ax.set_title(f"{speed / 1000:g} km/s (solid: pieces of 2 or more particles)")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
