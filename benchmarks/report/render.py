#!/usr/bin/env python3
"""The figures of a canyon benchmark report.

Usage: render.py REPORT_DIR

Draws every figure REPORT_DIR/summary.json lists (its "figures" array), from the numbers that file holds, so
a figure shows exactly what the tables and summary.json report. `canyon bench` and the Snakemake workflow
(through `canyon bench report`) both call this one renderer.
"""
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.exit(f"render.py: {error}; install Debian's python3-matplotlib and python3-numpy")

from boxplot_figures import boxplot_error, boxplot_time
from cost_figure import error_vs_time
from factor_figure import error_vs_factors
from trajectory_figures import trajectory_height, trajectory_top

DRAWERS = {
    "trajectory_top": trajectory_top,
    "trajectory_height": trajectory_height,
    "boxplot_error": boxplot_error,
    "boxplot_time": boxplot_time,
    "error_vs_time": error_vs_time,
    "error_vs_factors": error_vs_factors,
}


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    report = argv[1]
    with open(os.path.join(report, "summary.json")) as f:
        summary = json.load(f)
    for figure in summary["figures"]:
        kind = figure["kind"]
        if kind not in DRAWERS:
            sys.exit(f"render.py: {report}/summary.json asks for an unknown figure kind '{kind}'")
        sequence = summary["sequences"][figure["sequence"]]
        runs = [sequence["runs"][i] for i in figure["runs"]]
        fig = DRAWERS[kind](sequence, runs)
        path = os.path.join(report, figure["file"])
        os.makedirs(os.path.dirname(path), exist_ok=True)
        fig.savefig(path, dpi=110)
        plt.close(fig)
    print(f"render.py: {len(summary['figures'])} figures in {report}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv)
