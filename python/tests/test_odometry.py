"""canyon.Odometry on a simulated drive: its accuracy against the exact ground truth, and the CLI's poses."""
import numpy as np
import pytest

import canyon


def run(drive, **kwargs):
    seq = canyon.open_sequence(drive)
    odometry = canyon.Odometry(**kwargs)
    frames = [odometry.add_frame(seq.read(i).points, stamp=seq.stamps[i]) for i in range(len(seq))]
    return seq, odometry, frames


def test_gicp_odometry_follows_the_ground_truth(drive):
    seq, odometry, frames = run(drive, method="gicp")
    trajectory = odometry.trajectory
    assert trajectory.shape == (len(seq), 4, 4) and trajectory.dtype == np.float64
    np.testing.assert_array_equal(odometry.stamps, seq.stamps)
    np.testing.assert_array_equal(frames[-1].T_world_frame, trajectory[-1])
    assert all(f.registration.converged for f in frames[1:])
    assert set(frames[1].times) == {"preprocess", "features", "map", "optimize", "mapping", "total"}
    # Measured: 4.9 mm and 0.025 deg a frame, 3.6 cm at worst over the 20 frames (motion distortion and traffic
    # included); the bounds leave twice that.
    assert canyon.eval.rpe(seq.ground_truth, trajectory, delta=1)["rmse"] < 0.01
    assert canyon.eval.rpe(seq.ground_truth, trajectory, delta=1, relation="angle_deg")["rmse"] < 0.05
    assert canyon.eval.ape(seq.ground_truth, trajectory, align="se3")["max"] < 0.08


def test_frames_are_the_cli_frames(cli, drive, tmp_path):
    """Scans with every attribute, as `canyon odometry` reads them: the same poses, bit for bit (the file's
    numbers are shortest round-trip decimals)."""
    seq = canyon.open_sequence(drive)
    odometry = canyon.Odometry(method="gicp", backend="cpu")
    for i in range(len(seq)):
        odometry.add_frame(seq.read(i), stamp=seq.stamps[i])
    cli("odometry", drive, "-o", tmp_path / "run", "--method", "gicp", "--backend", "cpu")
    written = np.loadtxt(tmp_path / "run/poses_kitti.txt").reshape(-1, 3, 4)
    np.testing.assert_array_equal(odometry.trajectory[:, :3, :], written)


def test_default_stamps_and_per_point_times(drive):
    seq = canyon.open_sequence(drive)
    odometry = canyon.Odometry(method="gicp", deskew=True)
    for i in range(3):
        scan = seq.read(i)
        odometry.add_frame(scan.points, times=scan.time)
    np.testing.assert_allclose(odometry.stamps, [0.0, 0.1, 0.2])


def test_arrays_with_times_give_the_scans_poses(drive):
    """float32 arrays are copied in one block, float64 and strided ones row by row: the same poses."""
    seq = canyon.open_sequence(drive)
    runs = {kind: canyon.Odometry(method="gicp", backend="cpu", deskew=True) for kind in ("scan", "f32", "f64", "strided")}
    for i in range(4):
        scan, stamp = seq.read(i), seq.stamps[i]
        runs["scan"].add_frame(scan, stamp=stamp)
        runs["f32"].add_frame(np.array(scan.points), times=np.array(scan.time), stamp=stamp)
        runs["f64"].add_frame(scan.points.astype(np.float64), times=scan.time.astype(np.float64), stamp=stamp)
        wide = np.zeros((len(scan), 4), np.float32)
        wide[:, :3] = scan.points
        runs["strided"].add_frame(wide[:, :3], times=scan.time, stamp=stamp)
    for kind in ("f32", "f64", "strided"):
        np.testing.assert_array_equal(runs[kind].trajectory, runs["scan"].trajectory, err_msg=kind)


def test_an_unusable_scan_leaves_the_odometry_as_it_was(drive):
    seq = canyon.open_sequence(drive)
    odometry = canyon.Odometry()
    odometry.add_frame(seq.read(0))
    with pytest.raises(canyon.InputError, match="points after range filter"):
        odometry.add_frame(np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]))
    assert len(odometry.trajectory) == 1
    assert odometry.add_frame(seq.read(1)).index == 1
