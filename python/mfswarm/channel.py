"""The channel model of a config, vectorised over NumPy arrays of distances and positions.

The same numbers as `mfswarm channel` (3GPP TR 36.777 Annex B; docs/model.md section 4), with
the CLI's names and units: distances [m], losses [dB], rates [bit/s], energy [J/bit]. Every
distance and height is checked against the model's range first (ConfigError naming `d2d` or
`height`).
"""
import numpy as np

from . import _core
from .config import as_config

_UNITS = {"d3d_m": "m", "pl_los_db": "dB", "pl_nlos_db": "dB", "p_los": "1",
          "sigma_los_db": "dB", "sigma_nlos_db": "dB", "rate_los_bps": "bit/s",
          "rate_nlos_bps": "bit/s", "expected_rate_bps": "bit/s"}
_DESCRIPTIONS = {
    "d3d_m": "UAV-user distance in 3-D",
    "pl_los_db": "LOS path loss, with the free-space bound",
    "pl_nlos_db": "NLOS path loss",
    "p_los": "LOS probability",
    "sigma_los_db": "shadowing std of a LOS link",
    "sigma_nlos_db": "shadowing std of a NLOS link",
    "rate_los_bps": "rate of a LOS link, gain 1, no shadowing",
    "rate_nlos_bps": "rate of a NLOS link, gain 1, no shadowing",
    "expected_rate_bps": "expected rate over LOS/NLOS, shadowing and fading",
}


def _names(scenarios):
    if scenarios is None:
        return []
    return [scenarios] if isinstance(scenarios, str) else list(scenarios)


def _columns(config, d2d, heights, scenarios):
    """The core's columns over (scenario, height, distance) and the flat distances."""
    c = as_config(config)
    d = np.ascontiguousarray(np.ravel(np.asarray(d2d, dtype=float)))
    h = None if heights is None else [float(v) for v in np.ravel(np.asarray(heights, float))]
    return _core.channel_table(c._impl, d, h, _names(scenarios)), d


def table(config, d2d, heights=None, scenarios=None):
    """`mfswarm channel --csv` as a Dataset over (scenario, h_m, d2d_m): the config's channel
    at horizontal distances `d2d` [m], heights `heights` [m] (default: geometry.altitude) and
    models `scenarios` ("umi_av", "uma_av", "rma_av" or "all"; default: channel.scenario)."""
    import xarray as xr  # imported when first needed: it takes a second
    t, d = _columns(config, d2d, heights, scenarios)
    dims = ("scenario", "h_m", "d2d_m")
    data = {name: (dims, t[name], {"units": _UNITS[name], "description": _DESCRIPTIONS[name]})
            for name in _UNITS}
    coords = {"scenario": list(t["scenario"]), "h_m": ("h_m", np.asarray(t["h_m"]), {"units": "m"}),
              "d2d_m": ("d2d_m", d, {"units": "m"})}
    return xr.Dataset(data, coords=coords)


def _one(config, d2d, height, scenario, columns):
    """Columns of one model at one height, each of d2d's shape."""
    t, _ = _columns(config, d2d, None if height is None else [height],
                    None if scenario is None else [scenario])
    return {name: np.asarray(t[name])[0, 0].reshape(np.shape(d2d)) for name in columns}


def expected_rate(config, d2d, height=None, scenario=None):
    """E[R] over LOS/NLOS, shadowing and fading at horizontal distances d2d [m] (any shape),
    one link, at geometry.altitude (or `height`) [bit/s]."""
    return _one(config, d2d, height, scenario, ["expected_rate_bps"])["expected_rate_bps"]


def link_budget(config, d2d, height=None, scenario=None):
    """The link budget at d2d [m] (any shape): {"d3d_m", "pl_los_db", "pl_nlos_db", "p_los",
    "sigma_los_db", "sigma_nlos_db", "rate_los_bps", "rate_nlos_bps", "expected_rate_bps"},
    each an array of d2d's shape."""
    return _one(config, d2d, height, scenario, list(_UNITS))


def energy_floor(config):
    """The energy-per-bit floor (docs/model.md section 13): {"rate_best" [bit/s], "best_d2d"
    [m], "power_w" [W], "energy_floor" [J/bit]}; no policy's energy per bit is lower."""
    return dict(_core.energy_floor(as_config(config)._impl))


def rate_best(config):
    """R_best: one link's best expected rate over the scenario's distances [bit/s]."""
    return energy_floor(config)["rate_best"]


def user_averaged_rate(config, x, y=None):
    """R-bar, the expected rate averaged over the config's user layout, at UAV positions x [m]
    (and y in the plane), arrays of one shape [bit/s]: the expected_rate a solve puts in its
    table, at any point."""
    c = as_config(config)
    xs = np.asarray(x, dtype=float)
    ys = np.zeros_like(xs) if y is None else np.broadcast_to(np.asarray(y, dtype=float), xs.shape)
    out = _core.user_averaged_rate(c._impl, np.ascontiguousarray(xs.ravel()),
                                   np.ascontiguousarray(ys.ravel()))
    return np.asarray(out).reshape(xs.shape)
