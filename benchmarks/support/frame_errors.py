"""Frame-to-frame errors of a run against its sequence's ground truth, for the benchmark scripts' tables.

A frame fails when its motion from the previous frame is more than 0.2 m or 2 deg off the truth's.
"""
import numpy as np


def kitti_poses(path):
    p = np.loadtxt(path).reshape(-1, 3, 4)
    T = np.tile(np.eye(4), (len(p), 1, 1))
    T[:, :3, :] = p
    return T


def frame_errors(sequence, run):
    """(failed frames, frames compared, worst translation error in m) of run/poses_kitti.txt."""
    g = kitti_poses(sequence + '/groundtruth_kitti.txt')
    e = kitti_poses(run + '/poses_kitti.txt')
    failed, worst = 0, 0.0
    for k in range(1, len(e)):
        d = np.linalg.inv(np.linalg.inv(g[k - 1]) @ g[k]) @ (np.linalg.inv(e[k - 1]) @ e[k])
        t = np.linalg.norm(d[:3, 3])
        angle = np.degrees(np.arccos(np.clip((np.trace(d[:3, :3]) - 1) / 2, -1, 1)))
        worst = max(worst, t)
        failed += t > 0.2 or angle > 2.0
    return failed, len(e) - 1, worst
