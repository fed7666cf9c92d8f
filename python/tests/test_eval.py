"""canyon.eval against `canyon eval --json` on the same files, and on the same poses given as arrays."""
import numpy as np
import pytest

import canyon

STATISTICS = ("rmse", "mean", "median", "std", "min", "max", "sse")


def kitti_array(path):
    rows = np.loadtxt(path).reshape(-1, 3, 4)
    poses = np.zeros((len(rows), 4, 4))
    poses[:, :3, :] = rows
    poses[:, 3, 3] = 1.0
    return poses


def cli_statistics(cli, metric, ref, est, *flags):
    return cli("eval", metric, "--ref", ref, "--est", est, "--json", *flags, as_json=True)


def same(ours, theirs):
    assert set(ours) == set(STATISTICS)
    assert {k: ours[k] for k in STATISTICS} == {k: theirs[k] for k in STATISTICS}


@pytest.fixture(scope="module")
def kitti00(data):
    folder = data / "evo_trajectories"
    return folder / "KITTI_00_gt.txt", folder / "KITTI_00_ORB.txt"


@pytest.mark.parametrize("options,flags", [
    ({}, []),
    ({"delta": 100, "delta_unit": "meters", "relation": "angle_deg", "all_pairs": True},
     ["--delta", "100", "--delta-unit", "meters", "--relation", "angle_deg", "--all-pairs"]),
    ({"delta": 10, "align": "sim3", "pairs_from_reference": True},
     ["--delta", "10", "--align", "sim3", "--pairs-from-reference"]),
])
def test_rpe_files_and_arrays(cli, kitti00, options, flags):
    expected = cli_statistics(cli, "rpe", *kitti00, *flags)["statistics"]
    same(canyon.eval.rpe(*kitti00, **options), expected)
    same(canyon.eval.rpe(*(kitti_array(p) for p in kitti00), **options), expected)


def test_ape_with_alignment(cli, kitti00):
    expected = cli_statistics(cli, "ape", *kitti00, "--align", "se3", "--relation", "full")["statistics"]
    same(canyon.eval.ape(str(kitti00[0]), kitti_array(kitti00[1]), align="se3", relation="full"), expected)


def test_tum_association(cli, data):
    ref, est = data / "evo_trajectories/fr2_desk_groundtruth.txt", data / "evo_trajectories/fr2_desk_ORB.txt"
    expected = cli_statistics(cli, "ape", ref, est, "--format", "tum", "--align", "sim3", "--t-max-diff", "0.02")
    same(canyon.eval.ape(ref, est, format="tum", align="sim3", t_max_diff=0.02), expected["statistics"])


def test_kitti_drift(cli, kitti00):
    expected = cli_statistics(cli, "kitti", *kitti00)
    ours = canyon.eval.kitti(*kitti00)
    for key in ("translation_error_percent", "rotation_error_deg_per_m", "by_length", "by_speed"):
        assert ours[key] == expected[key]
    assert ours["segments"] == expected["pairs"]
    same(ours["translation_statistics"], expected["translation_statistics"])
    same(ours["rotation_statistics"], expected["rotation_statistics"])


def test_stamped_arrays_are_associated(drive):
    seq = canyon.open_sequence(drive)
    gt = seq.ground_truth
    # Every other estimate pose, stamped: association pairs each with its ground-truth pose.
    r = canyon.eval.ape(gt, gt[::2], ref_stamps=seq.stamps, est_stamps=seq.stamps[::2])
    assert r["max"] == 0.0
    with pytest.raises(ValueError, match="stamps for both"):
        canyon.eval.ape(gt, gt, ref_stamps=seq.stamps)
