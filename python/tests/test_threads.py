"""Long calls release the GIL: Python threads run while canyon registers, and concurrent calls agree."""
import threading
import time

import numpy as np

import canyon


def test_register_releases_the_gil(drive):
    seq = canyon.open_sequence(drive)
    target, source = seq.read(0), seq.read(1)
    durations, results = [], []

    def work():
        for _ in range(4):
            start = time.perf_counter()
            results.append(canyon.register(target, source, threads=1).T_target_source)
            durations.append(time.perf_counter() - start)

    worker = threading.Thread(target=work)
    worker.start()
    # Holding the GIL, a register would stall this loop for its whole length.
    gaps, last = [], time.perf_counter()
    while worker.is_alive():
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
    worker.join()
    assert max(gaps) < 0.5 * min(durations), (max(gaps), durations)
    assert all(np.array_equal(r, results[0]) for r in results)


def test_one_odometry_from_two_threads(drive):
    seq = canyon.open_sequence(drive)
    scans = [seq.read(i) for i in range(6)]
    shared = canyon.Odometry(threads=1)
    threads = [threading.Thread(target=lambda part=part: [shared.add_frame(s) for s in part])
               for part in (scans[:3], scans[3:])]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert shared.trajectory.shape == (6, 4, 4)  # frames in whichever order; none lost, nothing torn
