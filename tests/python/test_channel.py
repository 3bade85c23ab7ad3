"""mfswarm.channel: the CLI's `channel` numbers over NumPy arrays, the energy floor and R_best,
and R-bar at any position (the table's expected_rate at its cells)."""
import csv
import io

import numpy as np
import pytest

import mfswarm
from conftest import QUICK, cli

COLUMNS = ["d3d_m", "pl_los_db", "pl_nlos_db", "p_los", "rate_los_bps", "rate_nlos_bps",
           "expected_rate_bps"]


def test_the_table_equals_the_clis_csv_to_the_last_bit():
    d2d = [0.0, 12.5, 50.0, 300.0, 1000.0]
    out = cli("channel", "--scenario", "all", "--height", "100,300", "--d2d",
              ",".join(map(repr, d2d)), "--csv").stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    t = mfswarm.channel.table(None, d2d, heights=[100, 300], scenarios="all")
    assert list(t.scenario.values) == ["umi_av", "uma_av", "rma_av"]
    assert t.expected_rate_bps.dims == ("scenario", "h_m", "d2d_m")
    assert t.expected_rate_bps.attrs["units"] == "bit/s"
    for row in rows:
        cell = t.sel(scenario=row["scenario"], h_m=float(row["h_m"]), d2d_m=float(row["d2d_m"]))
        for c in COLUMNS:
            assert float(cell[c]) == float(row[c]), (row["scenario"], row["h_m"], c)  # %.17g


def test_functions_keep_the_shape_of_their_distances():
    config = mfswarm.load_config(QUICK)
    d = np.linspace(0.0, 300.0, 12).reshape(3, 4)
    rate = mfswarm.channel.expected_rate(config, d)
    assert rate.shape == (3, 4)
    assert np.all(np.diff(rate.ravel()) < 0)  # farther users, lower rates (LOS falls away)
    budget = mfswarm.channel.link_budget(config, d, height=100.0)
    assert budget["d3d_m"].shape == (3, 4)
    assert np.allclose(budget["d3d_m"], np.hypot(d, 100.0), rtol=1e-12)
    assert np.all(budget["pl_nlos_db"] >= budget["pl_los_db"])
    assert np.all((budget["p_los"] >= 0) & (budget["p_los"] <= 1))


def test_distances_and_heights_outside_the_model_are_config_errors():
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.channel.expected_rate(None, [10.0, 5000.0])
    assert e.value.key == "d2d" and "outside the UMi-AV model's range" in str(e.value)
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.channel.expected_rate(None, [10.0], height=10.0)
    assert e.value.key == "height"
    with pytest.raises(mfswarm.ConfigError) as e:
        mfswarm.channel.table(None, [1.0], scenarios="umx_av")
    assert e.value.key == "scenario"


def test_energy_floor_is_the_policys_and_rbar_is_its_expected_rate():
    config = mfswarm.load_config(QUICK)
    policy = mfswarm.solve(config)
    floor = mfswarm.channel.energy_floor(config)
    assert floor["rate_best"] == policy.rate_best == mfswarm.channel.rate_best(config)
    assert floor["energy_floor"] == policy.energy_floor
    assert floor["energy_floor"] == pytest.approx(floor["power_w"] / floor["rate_best"])
    # R_best is the best one link can expect: above every expected rate over the distances.
    assert floor["rate_best"] >= mfswarm.channel.expected_rate(config, np.linspace(0, 80, 81)).max()
    rbar = mfswarm.channel.user_averaged_rate(config, policy.x)
    assert np.array_equal(rbar, policy.expected_rate)  # the solver's R-bar, bit for bit


def test_rbar_in_the_plane():
    config = mfswarm.load_config(QUICK, {"geometry.dims": 2, "geometry.y_max": 40.0,
                                         "users.center_y": 20.0, "initial.mean_y": 20.0,
                                         "mfg.dx": 2.0})
    policy = mfswarm.solve(config)
    x, y = np.meshgrid(policy.x, policy.y, indexing="ij")
    rbar = mfswarm.channel.user_averaged_rate(config, x, y)
    assert rbar.shape == policy.expected_rate.shape
    assert np.allclose(rbar, policy.expected_rate, rtol=1e-12)
    # The rate is best over the users (a 20 m disc about (50, 20)).
    i, j = np.unravel_index(np.argmax(rbar), rbar.shape)
    assert abs(policy.x[i] - 50.0) <= 10.0 and abs(policy.y[j] - 20.0) <= 10.0
