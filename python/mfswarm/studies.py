"""The studies of the CLI as functions returning xarray Datasets: nash() (`mfswarm nash`),
ceiling() (`mfswarm ceiling`) and tune() (`mfswarm tune`). Each runs the command's code and reads
the file the command writes, built in memory; output=PATH also writes that file (atomically)."""
import io
import numbers
import os

from . import _core
from .config import Config, as_config, load_config, override_texts
from .files import group_with_root
from .policy import as_policy
from .progress import reporter


def _values_text(values):
    """--values text from a list of values, a "start:stop:step" range or one value."""
    if isinstance(values, str):
        return values
    if isinstance(values, (numbers.Number,)):
        values = [values]
    return ",".join(override_texts({"v": v})[0][2:] for v in values)


def nash(config, sizes, policy=None, deviation=None, replications=None, uav_runs=None,
         deviators=None, threads=None, progress=None, output=None):
    """The ε-Nash gap of `policy` (solved first when None) at the swarm sizes `sizes`, as
    `mfswarm nash`: a Dataset over `size` (gap_mf, gain, gain_ci95, ...) with the fits of ε(N)
    as attributes (docs/outputs.md, "Nash file"). `deviation` (a Policy or file) replaces the
    best response; `replications` / `uav_runs` / `deviators` are the CLI's flags."""
    c = as_config(config)
    p, d = as_policy(policy), as_policy(deviation)
    with reporter("nash", progress) as report:
        data = _core.nash(c._impl, [float(n) for n in sizes], None if p is None else p._impl,
                          None if d is None else d._impl, replications or 0, uav_runs or 0,
                          deviators or 0, threads, report, _path(output))
    import xarray as xr
    return xr.open_dataset(io.BytesIO(data), engine="h5netcdf")


def ceiling(config=None, axes=None, variants=None, overrides=None, output=None):
    """The energy floor and the drift baseline's saving ceiling of every cell of a sweep, as
    `mfswarm ceiling`: a Dataset over `cell` (the file's cells/ group) with the root's attributes.

    config: a Config, a dict, None (the defaults), or a study config file whose sweep: block gives
    the cells. axes: {"geometry.altitude": [25, 50, 100], ...} (or "25:100:25"), the CLI's --key
    and --values, several keys a grid. variants: ["baseline:costs.w_e=0", ...] as --variant.
    overrides apply to every cell (--set)."""
    keys = list(axes or {})
    values = [_values_text(v) for v in (axes or {}).values()]
    sets = override_texts(overrides)
    if isinstance(config, (str, os.PathLike)):
        impl, path = None, os.fspath(config)
        with open(path, "rb"):
            pass
    else:
        impl = load_config(config, overrides)._impl if not isinstance(config, Config) or sets \
            else config._impl
        path = ""
    data = _core.ceiling(impl, path, sets if impl is None else [], keys, values,
                         list(variants or []), _path(output))
    return group_with_root(data, "cells")


def tune(config, key, range, target, metric="time_avg_collision_fraction", threshold=0.2,
         tolerance=1e-4, max_evaluations=40, threads=None, progress=None, output=None):
    """The value of `key` in `range` (lo, hi) at which the mean-field `metric` meets `target`, as
    `mfswarm tune`, then verified by a flight: a Dataset of the search history (over
    `evaluation`) with the result as attributes (value, mf_metric, sim_metric,
    sim_metric_ci95, verified, ...). TargetUnreachable when the target cannot be met."""
    c = as_config(config)
    lo, hi = range
    with reporter("tune", progress) as report:
        data = _core.tune(c._impl, key, float(lo), float(hi), metric, float(target),
                          float(threshold), float(tolerance), int(max_evaluations), threads,
                          report, _path(output))
    return group_with_root(data, "history")


def _path(output):
    return "" if output is None else os.fspath(output)
