"""nash(), ceiling() and tune() run the CLI's studies: their Datasets hold the numbers of the
files `mfswarm nash`, `ceiling` and `tune` write, and output= writes those files."""
import numpy as np
import pytest
import xarray as xr

import mfswarm
from conftest import QUICK, SOURCE, assert_same_datasets, cli


def test_nash_equals_the_cli(tmp):
    cli("nash", "--config", QUICK, "--sizes", "4,16", "--replications", 6, "-q",
        "-o", tmp / "cli.h5")
    ds = mfswarm.nash(QUICK, [4, 16], replications=6, output=tmp / "py.h5")
    assert_same_datasets(tmp / "cli.h5", tmp / "py.h5")
    with xr.open_dataset(tmp / "cli.h5", engine="h5netcdf") as f:
        assert sorted(ds.data_vars) == sorted(f.data_vars)
        assert np.array_equal(ds.gap_mf.values, f.gap_mf.values)
        assert ds.attrs["gap_floor_mf"] == f.attrs["gap_floor_mf"]
    assert list(ds["size"].values) == [4, 16]
    # The mean-field gap of the best response is a gain: non-negative at every size.
    assert np.all(ds.gap_mf.values >= -1e-12)


def test_nash_checks_its_request_as_the_cli():
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.nash(QUICK, [1, 10])
    assert e.value.key == "sizes" and "from 2 to" in str(e.value)
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.nash(mfswarm.load_config(QUICK, {"sim.control": "none"}), [4])
    assert e.value.key == "sim.control"
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.nash(QUICK, [4], replications=1)
    assert e.value.key == "--replications"


def test_ceiling_equals_the_cli(tmp):
    cli("ceiling", "--config", QUICK, "--key", "geometry.altitude", "--values", "30,100,300",
        "-q", "-o", tmp / "cli.h5")
    ds = mfswarm.ceiling(QUICK, axes={"geometry.altitude": [30, 100, 300]}, output=tmp / "py.h5")
    assert_same_datasets(tmp / "cli.h5", tmp / "py.h5")
    assert ds.sizes["cell"] == 3 and ds.attrs["kind"] == "ceiling"
    # Lower, the link is better: the floor falls with the altitude's fall.
    assert np.all(np.diff(ds.energy_floor.values) > 0)
    assert np.all((ds.saving_ceiling.values >= 0) & (ds.saving_ceiling.values < 1))
    # A study config's sweep: block gives the cells, as `mfswarm ceiling --config` does.
    study = SOURCE / "configs" / "study_quick.yaml"
    cli("ceiling", "--config", study, "-q", "-o", tmp / "cli_study.h5")
    mfswarm.ceiling(study, output=tmp / "py_study.h5")
    assert_same_datasets(tmp / "cli_study.h5", tmp / "py_study.h5")


def test_tune_equals_the_cli(tmp):
    args = ["--key", "mfg.gamma", "--range", "1:100", "--target",
            "time_avg_collision_fraction=0.251", "--tolerance", "1e-4"]
    overrides = ["--set", "costs.congestion=gust", "--set", "sim.replications=4"]
    cli("tune", "--config", QUICK, *overrides, *args, "-q", "-o", tmp / "cli.h5")
    config = mfswarm.load_config(QUICK, {"costs.congestion": "gust", "sim.replications": 4})
    ds = mfswarm.tune(config, "mfg.gamma", (1, 100), 0.251, tolerance=1e-4, output=tmp / "py.h5")
    assert_same_datasets(tmp / "cli.h5", tmp / "py.h5", skip=("profile", "seconds"))  # timings
    assert ds.attrs["status"] == "found" and abs(ds.attrs["mf_metric"] - 0.251) <= 1e-4
    assert ds.sizes["evaluation"] == len(ds.value) >= 2
    with pytest.raises(mfswarm.TargetUnreachable) as e:
        mfswarm.tune(config, "mfg.gamma", (1, 2), 0.01, max_evaluations=4)
    assert "not reachable" in str(e.value) or "not met" in str(e.value)
