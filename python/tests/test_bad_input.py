"""Bad input raises a Python exception naming the argument; nothing brings the interpreter down."""
import numpy as np
import pytest

import canyon

rng = np.random.default_rng(3)
CLOUD = rng.uniform(-20, 20, (2000, 3)).astype(np.float32)


@pytest.mark.parametrize("points,message", [
    (np.zeros((100, 2), np.float32), r"target: expected a Scan or an \(N, 3\) array of float32 or float64, got shape \(100, 2\)"),
    (np.zeros((100, 3, 1), np.float32), r"got shape \(100, 3, 1\)"),
    (np.zeros(300, np.float32), r"got shape \(300,\)"),
    (CLOUD.astype(np.float16), "got dtype float16"),
    (CLOUD.astype(np.int32), "got dtype int32"),
    (CLOUD.astype(">f4"), "got dtype >f4"),
    (np.zeros((0, 3), np.float32), r"target: .* an empty array, shape \(0, 3\)"),
    ("not points", "got <class 'str'>"),
    (None, "got None"),
])
def test_bad_points(points, message):
    with pytest.raises(ValueError, match=message):
        canyon.register(points, CLOUD)


def test_source_is_named():
    with pytest.raises(ValueError, match=r"source: .*\(N, 3\)"):
        canyon.register(CLOUD, CLOUD[:, :2])


def test_non_finite_points_are_dropped_with_a_warning():
    dirty = CLOUD.copy()
    dirty[[5, 17, 400]] = [np.nan, 0, 0], [np.inf, 1, 1], [1, -np.inf, 2]
    with pytest.warns(RuntimeWarning, match="source: dropped 3 of 2000 points"):
        r = canyon.register(CLOUD, dirty)
    clean = np.delete(CLOUD, [5, 17, 400], axis=0)
    np.testing.assert_array_equal(r.T_target_source, canyon.register(CLOUD, clean).T_target_source)


def test_canyon_errors_keep_their_message():
    assert issubclass(canyon.InputError, ValueError) and issubclass(canyon.BackendError, RuntimeError)
    with pytest.raises(canyon.InputError, match="unknown method 'nope'"):
        canyon.register(CLOUD, CLOUD, method="nope")
    with pytest.raises(canyon.InputError, match="unknown parameter 'leaf'"):
        canyon.register(CLOUD, CLOUD, leaf=0.5)
    with pytest.raises(canyon.InputError, match="downsample.leaf' has the wrong type"):
        canyon.register(CLOUD, CLOUD, downsample={"leaf": "big"})
    with pytest.raises(canyon.InputError, match="target: scan has 2 points"):
        canyon.register(CLOUD[:2], CLOUD)
    with pytest.raises(canyon.InputError, match="unknown backend"):
        canyon.Odometry(backend="abacus")
    with pytest.raises(canyon.InputError, match="no-such.pcd"):
        canyon.read_scan("no-such.pcd")
    with pytest.raises(canyon.InputError):
        canyon.open_sequence("/nonexistent/drive")


def test_cuda_without_a_gpu_is_a_backend_error():
    try:
        canyon.register(CLOUD, CLOUD, backend="cuda")
    except canyon.BackendError as e:
        assert str(e).startswith("--backend cuda")
    else:
        pytest.skip("this build and machine run the CUDA backend")


def test_bad_init_threads_and_times():
    with pytest.raises(ValueError, match=r"init: expected a 4x4 array"):
        canyon.register(CLOUD, CLOUD, init=np.eye(3))
    with pytest.raises(ValueError, match="init: the last row"):
        canyon.register(CLOUD, CLOUD, init=np.ones((4, 4)))
    with pytest.raises(ValueError, match="init: not finite"):
        canyon.register(CLOUD, CLOUD, init=np.full((4, 4), np.nan))
    for threads in (-1, 100000):
        with pytest.raises(ValueError, match="threads: 0 .* to "):
            canyon.register(CLOUD, CLOUD, threads=threads)
    odometry = canyon.Odometry()
    with pytest.raises(ValueError, match=r"times: expected an \(N,\) array of seconds, N = 2000"):
        odometry.add_frame(CLOUD, times=np.zeros(10))
    with pytest.raises(ValueError, match="times: not finite at row 1"):
        odometry.add_frame(CLOUD, times=np.array([0.0, np.nan] + [0.0] * 1998))


def test_bad_eval_and_simulate_arguments(tmp_path):
    poses = np.tile(np.eye(4), (5, 1, 1))
    with pytest.raises(ValueError, match=r"est: expected an \(N, 4, 4\) array"):
        canyon.eval.rpe(poses, poses[:, :3, :])
    with pytest.raises(canyon.InputError, match="reference has 5 poses and the estimate 4"):
        canyon.eval.ape(poses, poses[:4])
    with pytest.raises(ValueError, match="relation: 'sideways' is none of trans_part"):
        canyon.eval.ape(poses, poses, relation="sideways")
    with pytest.raises(ValueError, match="delta: must be a positive"):
        canyon.eval.rpe(poses, poses, delta=0)
    with pytest.raises(ValueError, match="frames: 1 to 1000000"):
        canyon.simulate(tmp_path / "x", frames=0)
    with pytest.raises(canyon.InputError, match="preset"):
        canyon.simulate(tmp_path / "x", preset="moon", frames=1)
