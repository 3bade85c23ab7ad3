"""Python's solve and simulate give the CLI's files bit for bit, on the line and in the plane,
for the same config and seed and any thread count; the xarray views carry the files' names."""
import h5py
import numpy as np
import pytest
import xarray as xr

import mfswarm
from conftest import PLANE, QUICK, assert_same_datasets, cli, sets


@pytest.mark.parametrize("where", ["line", "plane"])
def test_solve_and_simulate_equal_the_cli_bit_for_bit(tmp, where):
    """solve() equals `mfswarm solve`; simulate() with the solved table equals `mfswarm run`
    (which flies the table in memory), and with the loaded file `mfswarm simulate --policy`
    (which flies the file: in the plane single precision, so the two runs differ there)."""
    overrides = {} if where == "line" else PLANE
    common = ["--config", QUICK, *sets(overrides), "--seed", 7, "-q"]
    cli("solve", *common, "--threads", 1, "-o", tmp / "cli_policy.h5")
    cli("simulate", *common, "--threads", 2, "--policy", tmp / "cli_policy.h5",
        "-o", tmp / "cli_simulate.h5")
    cli("run", *common, "--threads", 2, "-o", tmp / "cli_run.h5")

    config = mfswarm.load_config(QUICK, overrides)
    policy = mfswarm.solve(config, threads=2)
    policy.save(tmp / "py_policy.h5")
    assert_same_datasets(tmp / "cli_policy.h5", tmp / "py_policy.h5")
    run = mfswarm.simulate(config, policy, seed=7, threads=1)
    run.save(tmp / "py_run.h5")
    assert_same_datasets(tmp / "cli_run.h5", tmp / "py_run.h5", skip=("profile", "policy"))
    loaded = mfswarm.simulate(config, mfswarm.load_policy(tmp / "cli_policy.h5"), seed=7)
    loaded.save(tmp / "py_simulate.h5")
    assert_same_datasets(tmp / "cli_simulate.h5", tmp / "py_simulate.h5")
    if where == "line":  # the line's file is the table exactly: every run is the same
        assert_same_datasets(tmp / "cli_run.h5", tmp / "py_simulate.h5", skip=("profile", "policy"))
    # The summary is the file's: the mean and CI of the time-averaged collision fraction.
    s = run.summary["time_avg_collision_fraction"]
    with h5py.File(tmp / "cli_run.h5", "r") as f:
        stored = f["summaries/time_avg_collision_fraction"].attrs
        assert s["mean"] == stored["mean"] and s["ci95"] == stored["ci95"]
    assert 0.0 < s["mean"] < 1.0 and s["ci95"] > 0.0 and s["defined"] == run.replications


def test_line_table_in_memory_is_the_file_exactly(tmp):
    """On the line the file stores the table exactly (double, every level): the views equal it."""
    policy = mfswarm.solve(QUICK)
    policy.save(tmp / "p.h5")
    with xr.open_dataset(tmp / "p.h5", engine="h5netcdf") as f:
        for name in ("velocity", "density", "value", "expected_rate", "collision_fraction"):
            assert np.array_equal(getattr(policy, name), f[name].values), name
        assert np.array_equal(policy.x, f.x.values) and np.array_equal(policy.time, f.time.values)


@pytest.mark.parametrize("where", ["line", "plane"])
def test_to_xarray_has_the_files_names_dimensions_and_attributes(tmp, where):
    config = mfswarm.load_config(QUICK, {} if where == "line" else PLANE)
    policy = mfswarm.solve(config)
    policy.save(tmp / "p.h5")
    view = policy.to_xarray()
    with xr.open_dataset(tmp / "p.h5", engine="h5netcdf") as f:
        assert sorted(view.data_vars) == sorted(f.data_vars)
        assert dict(view.sizes) == dict(f.sizes)
        for name, var in f.variables.items():
            assert view[name].dims == var.dims, name
            assert view[name].attrs == var.attrs, name
        provenance = {"software", "version", "created", "kind", "command"}
        assert set(f.attrs) - provenance == set(view.attrs)
        for key in view.attrs:
            assert np.all(view.attrs[key] == f.attrs[key]), key
        if where == "plane":  # stored in single precision; the view is the double table
            assert f.velocity.dtype == np.float32 and view.velocity.dtype == np.float64
            assert np.array_equal(view.velocity.values.astype(np.float32), f.velocity.values)


def test_run_to_xarray_is_the_run_files_tree(tmp):
    config = mfswarm.load_config(QUICK, {"sim.replications": 3})
    run = mfswarm.simulate(config, mfswarm.solve(config), seed=3)
    run.save(tmp / "r.h5")
    tree, opened = run.to_xarray(), mfswarm.open(tmp / "r.h5")
    assert sorted(tree) == sorted(opened)
    assert "/series/collision_fraction" in tree
    for group in tree:
        a, b = tree[group], opened[group]
        assert sorted(a.variables) == sorted(b.variables), group
        for name in a.variables:
            assert a[name].dims == b[name].dims
            x, y = a[name].values, b[name].values
            assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), (group, name)


def test_a_policy_of_another_scenario_is_refused_naming_each_key(tmp):
    """As `mfswarm simulate --policy`: every key the table depends on that differs is named,
    with both values; sim.* may differ."""
    policy = mfswarm.solve(mfswarm.load_config(QUICK, {"mfg.gamma": 10}))
    other = mfswarm.load_config(QUICK, {"mfg.gamma": 1, "costs.w_f": 2})
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.simulate(other, policy)
    assert [p.key for p in e.value.problems] == ["costs.w_f", "mfg.gamma"]
    assert "its Policy.config shows it" in str(e.value)
    run = mfswarm.simulate(mfswarm.load_config(QUICK, {"mfg.gamma": 10, "sim.dt": 0.1}), policy,
                           replications=2)
    assert run.replications == 2
    with pytest.raises(mfswarm.ConfigError) as e:  # table control needs a policy
        mfswarm.simulate(QUICK)
    assert e.value.key == "policy"
    assert mfswarm.simulate(mfswarm.load_config(QUICK, {"sim.control": "none"}),
                            replications=2).replications == 2
