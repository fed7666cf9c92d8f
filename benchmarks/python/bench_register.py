"""canyon.register and canyon.Odometry from Python beside the CLI's own frame times, on the real HDL-32E pair.

The CLI's time is what `canyon odometry` writes to frames.csv for the pair as a two-frame sequence: the
registration of the pair is frame 1's total (preprocess, covariances, target) plus frame 2's total less its
`map` (the next frame's target, which register does not build). Python's times are wall clock around the call,
numpy arrays in (one copy into canyon's cloud) or Scans in (no copy). Medians of REPEATS interleaved rounds,
and the median of the per-round ratios.

Then the steady state, which is what a script feeding many frames sees: a 40-frame simulated canyon drive,
the CLI's frame totals beside add_frame's wall clock over the same scans as numpy points and times, median of
frames 5 on, each round checking that both end at the same pose.

Every process runs with freed memory kept (glibc's MALLOC_MMAP_THRESHOLD_ and MALLOC_TRIM_THRESHOLD_, the
values of benchmarks/registration/steady_heap.hpp), so that no side pays page faults the other does not; HEAP
`glibc` keeps glibc's defaults, under which an array's copy can land on fresh pages (up to ~5 ms a scan here).

Usage: PYTHONPATH=build/python /usr/bin/python3 benchmarks/python/bench_register.py [DATA_DIR] [REPEATS=15]
       [THREADS=2] [HEAP=steady|glibc]   (the CLI is build/bin/canyon beside the module, or $CANYON_CLI)
"""
import csv
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import numpy as np

STEADY_HEAP = {"MALLOC_MMAP_THRESHOLD_": str(32 << 20), "MALLOC_TRIM_THRESHOLD_": str(1 << 30)}
if sys.argv[4:5] != ["glibc"] and any(os.environ.get(k) != v for k, v in STEADY_HEAP.items()):
    os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, **STEADY_HEAP})  # glibc reads them at start

import canyon  # noqa: E402 (after the re-exec)

data = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else os.environ.get("CANYON_DATA", "../shared/data"))
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 15
threads = int(sys.argv[3]) if len(sys.argv) > 3 else 2
SEQUENCE_FRAMES = 40
cli = os.environ.get("CANYON_CLI") or str(pathlib.Path(canyon.__file__).resolve().parent.parent / "bin" / "canyon")
files = [data / "fast_gicp_pair/251370668.pcd", data / "fast_gicp_pair/251371071.pcd"]
with warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)
    scans = [canyon.read_scan(f) for f in files]
arrays = [s.points for s in scans]
work = pathlib.Path(tempfile.mkdtemp())
(work / "pair").mkdir()
for f in files:
    (work / "pair" / f.name).symlink_to(f)


def wall_ms(call):
    start = time.perf_counter()
    result = call()
    return (time.perf_counter() - start) * 1e3, result


def cli_frames():
    subprocess.run([cli, "odometry", work / "pair", "-o", work / "run", "--method", "gicp", "--backend", "cpu",
                    "--threads", str(threads)], check=True, capture_output=True)
    with open(work / "run/frames.csv") as f:
        return [{k: float(v) for k, v in row.items() if k.endswith("_ms")} for row in csv.DictReader(f)]


# One register in a fresh interpreter, as the CLI's is in a fresh process: a new process pays page faults for
# every buffer it first touches (an array's copy among them), which later calls in the same process do not.
COLD = """import sys, time, warnings, canyon
warnings.simplefilter("ignore")
t, s = (canyon.read_scan(f) for f in sys.argv[1:3])
if sys.argv[4] == "numpy":
    t, s = t.points, s.points
start = time.perf_counter()
canyon.register(t, s, method="gicp", backend="cpu", threads=int(sys.argv[3]))
print((time.perf_counter() - start) * 1e3)"""


def cold_register(kind):
    out = subprocess.run([sys.executable, "-c", COLD, *map(str, files), str(threads), kind], check=True,
                         capture_output=True, text=True).stdout
    return float(out)


def odometry_frame2():
    odometry = canyon.Odometry(method="gicp", backend="cpu", threads=threads)
    odometry.add_frame(arrays[0], stamp=0.0)
    ms, frame = wall_ms(lambda: odometry.add_frame(arrays[1], stamp=0.1))
    return ms, frame.times["total"]


rows = {k: [] for k in ("cli register", "py fresh process (numpy)", "py fresh process (Scan)", "py register (numpy)",
                        "py register (Scan)", "cli frame 2", "py add_frame (numpy)", "py add_frame: its own total")}
for r in range(repeats + 2):  # two warm-up rounds
    first, second = cli_frames()
    cold = cold_register("numpy"), cold_register("Scan")
    # Untimed: the first call after the subprocesses pays for the caches and heap they took. Then numpy and
    # Scans in turn, in alternating order.
    register = lambda pair: wall_ms(lambda: canyon.register(*pair, method="gicp", backend="cpu", threads=threads))[0]
    register(arrays)
    if r % 2:
        reg_scan, reg_numpy = register(scans), register(arrays)
    else:
        reg_numpy, reg_scan = register(arrays), register(scans)
    add_ms, add_total = odometry_frame2()
    if r < 2:
        continue
    for key, value in zip(rows, (first["total_ms"] + second["total_ms"] - second["map_ms"], *cold, reg_numpy, reg_scan,
                                 second["total_ms"], add_ms, add_total)):
        rows[key].append(value)

# Steady state (see the docstring); the scans are read once, so only add_frame's own work is timed.
drive = canyon.simulate(work / "drive", preset="canyon", frames=SEQUENCE_FRAMES, seed=3)
sequence = canyon.open_sequence(drive)
scans_in_order = [sequence.read(i) for i in range(len(sequence))]
inputs = [(np.array(s.points), np.array(s.time)) for s in scans_in_order]


def cli_sequence():
    subprocess.run([cli, "odometry", drive, "-o", work / "seq", "--method", "gicp", "--backend", "cpu",
                    "--threads", str(threads)], check=True, capture_output=True)
    with open(work / "seq/frames.csv") as f:
        totals = [float(row["total_ms"]) for row in csv.DictReader(f)]
    return totals, np.loadtxt(work / "seq/poses_kitti.txt")[-1]


def py_sequence():
    odometry = canyon.Odometry(method="gicp", backend="cpu", threads=threads)
    walls = []
    for (points, times), stamp in zip(inputs, sequence.stamps):
        walls.append(wall_ms(lambda: odometry.add_frame(points, times=times, stamp=stamp))[0])
    return walls, odometry.trajectory[-1][:3].reshape(-1)


seq_rows = {"cli frame (median of frames 5+)": [], "py add_frame (median of frames 5+)": [], "ratio": []}
for r in range(repeats + 1):  # one warm-up round
    if r % 2:
        (cli_ms, cli_last), (py_ms, py_last) = cli_sequence(), py_sequence()
    else:
        (py_ms, py_last), (cli_ms, cli_last) = py_sequence(), cli_sequence()
    if not np.allclose(cli_last, py_last, atol=1e-6):
        sys.exit(f"the CLI and Python end at different poses: {cli_last} vs {py_last}")
    if r < 1:
        continue
    a, b = statistics.median(cli_ms[5:]), statistics.median(py_ms[5:])
    for key, value in zip(seq_rows, (a, b, b / a)):
        seq_rows[key].append(value)

heap = "glibc's default heap" if sys.argv[4:5] == ["glibc"] else "freed memory kept"
print(f"real HDL-32E pair, gicp, cpu backend, {threads} threads, {heap}, {repeats} rounds, median ms (min, max)")
for key, values in rows.items():
    print(f"  {key:30s} {statistics.median(values):8.2f}  ({min(values):.2f}, {max(values):.2f})")
# Ratios per round (each round's runs are back to back, so a change of load hits both sides alike).
for a, b in (("py fresh process (numpy)", "cli register"), ("py fresh process (Scan)", "cli register"),
             ("py register (numpy)", "cli register"),
             ("py register (numpy)", "py register (Scan)"),
             ("py add_frame (numpy)", "cli frame 2"), ("py add_frame (numpy)", "py add_frame: its own total")):
    ratio = statistics.median(x / y for x, y in zip(rows[a], rows[b]))
    print(f"  {a} / {b}: {ratio:.3f}")
print(f"simulated canyon drive, {SEQUENCE_FRAMES} frames, gicp, cpu backend, {threads} threads, {repeats} rounds, median ms (min, max)")
for key, values in seq_rows.items():
    print(f"  {key:36s} {statistics.median(values):8.3f}  ({min(values):.3f}, {max(values):.3f})")
