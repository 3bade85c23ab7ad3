"""Shared by the Python module's tests (tests/python, run by ctest as Python.*): the mfswarm
executable they compare with, the repository's configs, and small scenarios on the line and in
the plane that solve and fly in about a second."""
import os
import pathlib
import subprocess

import h5py
import numpy as np
import pytest

SOURCE = pathlib.Path(os.environ.get("MFSWARM_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("MFSWARM_BINARY", str(SOURCE / "build" / "mfswarm"))
QUICK = str(SOURCE / "configs" / "quick.yaml")
PAPER = str(SOURCE / "configs" / "paper.yaml")
PAPER_PLANE = str(SOURCE / "configs" / "paper_plane.yaml")

# configs/quick.yaml in the plane: 40 m x 100 m on 2 m cells over 4 s, 6 replications of 20 UAVs.
PLANE = {"geometry.dims": 2, "geometry.y_max": 40.0, "users.center_y": 20.0,
         "initial.mean_y": 20.0, "mfg.dx": 2.0, "time.horizon": 4.0, "sim.replications": 6}


def cli(*args, check=True):
    """Runs the mfswarm executable; the completed process (stdout, stderr as text)."""
    r = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"mfswarm {' '.join(map(str, args))} exited {r.returncode}:\n"
                             f"{r.stderr}")
    return r


def sets(overrides):
    """--set arguments for a dict of overrides."""
    out = []
    for k, v in overrides.items():
        out += ["--set", f"{k}={v}"]
    return out


def datasets(path, skip=("profile",)):
    """Every dataset of an HDF5 file by path, as NumPy arrays (groups named in `skip` left out:
    the timing profile differs from run to run)."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and not any(
                    part in skip for part in name.split("/")):
                out[name] = obj[()]
        f.visititems(visit)
    return out


def assert_same_datasets(a, b, skip=("profile",)):
    """The two files hold the same datasets, bit for bit (NaN where the other has NaN)."""
    da, db = datasets(a, skip), datasets(b, skip)
    assert sorted(da) == sorted(db)
    for name in da:
        x, y = np.asarray(da[name]), np.asarray(db[name])
        assert x.dtype == y.dtype and x.shape == y.shape, name
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint8), y.view(np.uint8)), name  # bits
        else:
            assert np.array_equal(x, y), name


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
