#!/usr/bin/env python3
"""The memory curve of bench_soak runs: resident memory and odometry time per frame against frames done.

Usage: plot_soak.py OUT.png LABEL=RUN.csv [LABEL=RUN.csv ...]

Each CSV is what bench_soak --csv wrote (frame,rss_mb,ms_per_frame,device_mb); the device pool is drawn
where a run sampled it.
"""
import csv
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
except ImportError as error:
    sys.exit(f"plot_soak.py: {error}; install Debian's python3-matplotlib")

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
from figure_style import new_figure, run_color  # noqa: E402


def read_run(path):
    rows = list(csv.DictReader(open(path)))
    frames = [int(r["frame"]) for r in rows]
    device = [float(r["device_mb"]) for r in rows if r["device_mb"]]
    return frames, [float(r["rss_mb"]) for r in rows], [float(r["ms_per_frame"]) for r in rows], device


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        sys.exit(__doc__)
    fig, (memory, times) = new_figure({"label": "bench_soak"}, "memory and time over a long drive", columns=2)
    for index, spec in enumerate(argv[2:]):
        label, path = spec.split("=", 1)
        frames, rss, ms, device = read_run(path)
        color = run_color(index)
        memory.plot(frames, rss, color=color, label=f"{label} RSS")
        if device:
            memory.plot(frames, device, color=color, linestyle=":", label=f"{label} device pool")
        if any(ms):  # a --simulate-only run times no odometry
            times.plot(frames, ms, color=color, label=label)
    memory.set_xlabel("frames done")
    memory.set_ylabel("resident memory [MB]")
    memory.legend()
    times.set_xlabel("frames done")
    times.set_ylabel("odometry ms per frame (mean since the last sample)")
    times.legend()
    fig.savefig(argv[1], dpi=120)


if __name__ == "__main__":
    main(sys.argv)
