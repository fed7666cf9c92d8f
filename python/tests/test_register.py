"""canyon.register against `canyon register` on the real HDL-32E pair: the same pose, bit for bit."""
import warnings

import numpy as np
import pytest

import canyon


def read(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # the files' NaN and (0,0,0) returns
        return canyon.read_scan(path)


def cli_pose(cli, pair, method, *flags):
    j = cli("register", *pair, "--json", "--backend", "cpu", "--method", method, *flags, as_json=True)
    return np.array(j["T_target_source"]), j


def same_result(r, j):
    assert r.converged == j["converged"] and r.iterations == j["iterations"] and r.inliers == j["inliers"]
    assert r.error == j["error"]
    assert r.min_eigenvalue_rotation == j["min_eigenvalue_rotation"]


def test_gicp_from_numpy_matches_the_cli_bit_for_bit(cli, pair):
    target, source = (read(p).points for p in pair)
    r = canyon.register(target, source, method="gicp", backend="cpu")
    expected, j = cli_pose(cli, pair, "gicp")
    assert r.T_target_source.dtype == np.float64 and r.T_target_source.shape == (4, 4)
    np.testing.assert_array_equal(r.T_target_source, expected)
    same_result(r, j)
    assert r.converged and r.H.shape == (6, 6)
    np.testing.assert_allclose(r.H, r.H.T, rtol=1e-12, atol=1e-9)


def test_float64_and_strided_arrays_give_the_same_pose(pair):
    target, source = (read(p).points for p in pair)
    reference = canyon.register(target, source).T_target_source
    np.testing.assert_array_equal(canyon.register(target.astype(np.float64), source).T_target_source, reference)
    wide = np.zeros((len(source), 5), np.float32)
    wide[:, 1:4] = source  # a strided view, read in place
    np.testing.assert_array_equal(canyon.register(target, wide[:, 1:4]).T_target_source, reference)
    np.testing.assert_array_equal(canyon.register(target, np.asfortranarray(source)).T_target_source, reference)


@pytest.mark.parametrize("method", ["gicp", "vgicp", "ndt-omp", "loam"])
def test_scans_with_their_attributes_match_the_cli(cli, pair, method):
    target, source = read(pair[0]), read(pair[1])
    r = canyon.register(target, source, method=method)
    expected, j = cli_pose(cli, pair, method)
    np.testing.assert_array_equal(r.T_target_source, expected)
    same_result(r, j)


def test_parameters_and_initial_guess_as_the_cli_takes_them(cli, pair, tmp_path):
    target, source = read(pair[0]), read(pair[1])
    init = np.eye(4)
    init[:3, 3] = [0.3, -0.2, 0.05]
    np.savetxt(tmp_path / "init.txt", init, fmt="%.17g")
    r = canyon.register(target, source, init=init, downsample={"leaf": 0.5}, max_correspondence_distance=2.0,
                        threads=1)
    (tmp_path / "config.json").write_text('{"max_correspondence_distance": 2.0}')
    expected, j = cli_pose(cli, pair, "gicp", "--init", tmp_path / "init.txt", "--downsample", "0.5",
                           "--config", tmp_path / "config.json", "--threads", "1")
    np.testing.assert_array_equal(r.T_target_source, expected)
    same_result(r, j)
