"""Shared fixtures: the CLI to compare with, the real data (CANYON_DATA) and one small simulated drive."""
import json
import os
import pathlib
import subprocess

import pytest

import canyon


def _cli_path():
    # CTest passes the build's CLI; run by hand, the module sits in build/python beside build/bin.
    return os.environ.get("CANYON_CLI") or str(pathlib.Path(canyon.__file__).resolve().parent.parent / "bin" / "canyon")


@pytest.fixture(scope="session")
def cli():
    path = _cli_path()
    if not os.access(path, os.X_OK):
        pytest.skip(f"no canyon CLI at {path} (set CANYON_CLI)")

    def run(*args, as_json=False):
        out = subprocess.run([path, *map(str, args)], check=True, capture_output=True, text=True).stdout
        return json.loads(out) if as_json else out

    return run


@pytest.fixture(scope="session")
def data():
    root = os.environ.get("CANYON_DATA")
    if not root:
        pytest.skip("CANYON_DATA is unset: the real scans are not here")
    return pathlib.Path(root)


@pytest.fixture(scope="session")
def pair(data):
    """The real HDL-32E pair: target, source."""
    folder = data / "fast_gicp_pair"
    return folder / "251370668.pcd", folder / "251371071.pcd"


@pytest.fixture(scope="session")
def drive(tmp_path_factory):
    """A 20-frame urban-canyon drive with exact ground truth, written by canyon.simulate."""
    return canyon.simulate(tmp_path_factory.mktemp("sim") / "drive", preset="canyon", frames=20, seed=7)
