"""read_scan and open_sequence: views of canyon's memory, on scan directories and recordings."""
import gc

import numpy as np
import pytest

import canyon


def test_read_scan_gives_views_that_outlive_the_scan(pair):
    with pytest.warns(RuntimeWarning, match="dropped"):  # the HDL-32E files hold NaN and (0,0,0) returns
        scan = canyon.read_scan(pair[0])
    points = scan.points
    assert points.dtype == np.float32 and points.shape == (len(scan), 3)
    assert np.shares_memory(points, scan.points)  # no copy per access
    assert scan.intensity.shape == (len(scan),) and scan.ring is None and scan.time is None
    assert len(scan) + scan.dropped_nonfinite + scan.dropped_zero == scan.points_in_file
    total = float(points.astype(np.float64).sum())
    del scan
    gc.collect()
    assert float(points.astype(np.float64).sum()) == total  # the array keeps the scan alive


def test_simulated_sequence(drive):
    seq = canyon.open_sequence(drive)
    assert len(seq) == 20 and seq.stamp_source == "times.txt"
    np.testing.assert_array_equal(seq.stamps, np.loadtxt(drive / "times.txt"))
    assert seq.stamps.dtype == np.float64
    assert seq.ground_truth.shape == (20, 4, 4)
    scan = seq.read(-1)
    assert scan.points.shape[1] == 3 and scan.ring.dtype == np.uint16 and scan.time.dtype == np.float32
    assert seq.frame_name(-1) == seq.frame_name(19)
    with pytest.raises(IndexError):
        seq.read(20)


def test_recordings_hold_the_same_frames(data):
    """The ROS 2 fixtures are the first two rotations of the ROS 1 bag, bit for bit (ros2_bags/README.md)."""
    bag = canyon.open_sequence(data / "velodyne_reference/bags/hdl32_pcap_lz4.bag")
    mcap = canyon.open_sequence(data / "ros2_bags/hdl32_pcap_2scans.mcap", topic="/velodyne_points")
    sqlite = canyon.open_sequence(data / "ros2_bags/hdl32_pcap_2scans_sqlite3")
    assert len(mcap) == len(sqlite) == 2 and len(bag) >= 2
    for i in range(2):
        a, b, c = bag.read(i), mcap.read(i), sqlite.read(i)
        for field in ("points", "intensity", "ring", "time"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
            np.testing.assert_array_equal(getattr(b, field), getattr(c, field))
    np.testing.assert_array_equal(mcap.stamps, bag.stamps[:2])


def test_pcap_frames(data):
    pcap = canyon.open_sequence(data / "velodyne_ouster_pcaps/hdl32_example.pcap")
    assert len(pcap) >= 5 and np.all(np.diff(pcap.stamps) > 0)
    scan = pcap.read(1)
    assert len(scan) > 10000 and scan.ring.max() == 31


def test_methods_are_the_registry(cli):
    rows = [line for line in cli("methods").splitlines() if line.startswith("| `")]
    assert canyon.methods() == [row.split("`")[1] for row in rows]
