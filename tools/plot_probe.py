#!/usr/bin/env python3
"""Free-surface velocity histories of [[probe]] records, as a VISAR record is read.

    plot_probe.py OUT.png PROBE.csv [PROBE.csv ...]

Each PROBE.csv is a run's <basename>_probe_<name>.csv (docs/output-format.md); when the
<basename>_probe_<name>_summary.txt written at the end of the run lies beside it, its first
maximum and pull-back minimum are marked and its acoustic spall strength is given in the legend.
"""
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def summary_of(csv_path):
    path = os.path.splitext(csv_path)[0] + "_summary.txt"
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return dict(line.strip().split(" = ", 1) for line in f
                    if " = " in line and not line.startswith("#"))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, files = sys.argv[1], sys.argv[2:]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for path in files:
        record = np.genfromtxt(path, delimiter=",", names=True)
        label = os.path.basename(path).replace(".csv", "")
        s = summary_of(path)
        if s is not None and s.get("status") == "pullback":
            label += f", 0.5 rho0 c0 du = {float(s['spall_strength']) / 1e9:.2f} GPa"
        line, = ax.plot(record["time"] * 1e6, record["velocity"], label=label)
        if s is not None and s.get("status") == "pullback":
            ax.plot([float(s["peak_time"]) * 1e6, float(s["pullback_time"]) * 1e6],
                    [float(s["peak_velocity"]), float(s["pullback_velocity"])], "o",
                    color=line.get_color())
            print(f"{path}: peak {float(s['peak_velocity']):.2f} m/s, pull-back to "
                  f"{float(s['pullback_velocity']):.2f} m/s, "
                  f"{float(s['spall_strength']) / 1e9:.3f} GPa")
    ax.set_ylim(top=1.3 * ax.get_ylim()[1])  # room for the legend above the records
    ax.set_xlabel("time (us)")
    ax.set_ylabel("free-surface velocity (m/s)")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
