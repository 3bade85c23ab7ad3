"""mfswarm.open(): any mfswarm output as its groups in xarray (a dict of Datasets where xarray
has no DataTree), with the file's names; anything else is refused."""
import h5py
import numpy as np
import pytest
import xarray as xr

import mfswarm
from conftest import QUICK, SOURCE, cli


def test_every_kind_of_file_opens_with_every_group(tmp):
    cli("run", "--config", QUICK, "--set", "sim.replications=3", "-q", "-o", tmp / "run.h5")
    cli("sweep", "--config", SOURCE / "tests" / "data" / "cucker_smale_sweep.yaml", "--threads",
        1, "-q", "-o", tmp / "sweep.h5")
    mfswarm.solve(QUICK).save(tmp / "policy.h5")
    for name in ("run.h5", "sweep.h5", "policy.h5"):
        tree = mfswarm.open(tmp / name)
        with h5py.File(tmp / name, "r") as f:
            kind = f.attrs["kind"]
            groups = ["/"]
            f.visititems(lambda n, o: groups.append("/" + n) if isinstance(o, h5py.Group)
                         and not n.startswith("points/") else None)
        if hasattr(xr, "DataTree"):
            assert sorted(g for g in tree.groups) == sorted(groups)
            continue
        assert sorted(tree) == sorted(groups), name
        assert tree["/"].attrs["kind"] == kind
        for g, ds in tree.items():
            assert isinstance(ds, xr.Dataset)
            for var in ds.variables.values():
                assert not any(str(d).startswith("phony_dim") for d in var.dims), (name, g)
    run = mfswarm.open(tmp / "run.h5")
    assert run["/series/collision_fraction"]["mean"].dims == ("time",)
    policy = mfswarm.open(tmp / "run.h5")["/policy"]
    assert np.array_equal(policy.velocity.values,
                          mfswarm.load_policy(tmp / "run.h5").velocity)


def test_files_that_are_not_mfswarm_outputs_are_refused(tmp):
    with pytest.raises(FileNotFoundError):
        mfswarm.open(tmp / "missing.h5")
    with h5py.File(tmp / "other.h5", "w") as f:
        f["x"] = [1.0, 2.0]
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.open(tmp / "other.h5")
    assert "not an mfswarm output file" in str(e.value)
    (tmp / "text.h5").write_text("hello")
    with pytest.raises(OSError):
        mfswarm.open(tmp / "text.h5")
