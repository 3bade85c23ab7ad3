"""Policies: solve() (`mfswarm solve`), load_policy() and the Policy they return.

A Policy's arrays (velocity, density, expected_rate, ...) are read-only NumPy views of the C++
table's own memory: nothing is copied, and to_xarray() wraps the same memory with the policy
file's dimension and attribute names. save() writes the file `mfswarm solve` writes.
"""
import os

from . import _core
from .config import Config, _check_readable, as_config
from .immutable import Immutable
from .progress import reporter


class Policy(Immutable):
    """A mean-field policy table (docs/outputs.md, "Policy file"), solved or loaded.

    Arrays over (time, x[, y][, component]) in the file's units: velocity [m/s], grad_psi,
    flock_q, flock_s, density [1/m^dims], value, expected_rate [bit/s] over (x[, y]),
    collision_fraction over (time). Read-only views; None for an array the table does not hold.
    """
    __slots__ = ()

    @property
    def dims(self):
        return self._impl.dims

    @property
    def config(self):
        """The Config it was solved for (None when a file's stored config no longer loads)."""
        c = self._impl.config
        return None if c is None else Config(c)

    @property
    def source(self):
        """The file it was loaded from, or "<solved in Python>"."""
        return self._impl.source

    @property
    def report(self):
        """How the fixed point went: status, iterations, residuals, seconds, profile, ..."""
        return self._impl.report

    @property
    def status(self):
        return self.report["status"]

    @property
    def rate_best(self):
        """R_best [bit/s] (docs/model.md section 13)."""
        return self._impl.rate_best

    @property
    def energy_floor(self):
        """E_floor = (P_u + a_e) / R_best [J/bit]."""
        return self._impl.energy_floor

    def mf_metric(self, metric="time_avg_collision_fraction", threshold=0.2):
        """The mean-field prediction of a reliability metric (time_avg_collision_fraction,
        final_collision_fraction, or time_below [s] the collision fraction `threshold`) on the
        flight's sample times: what `mfswarm tune` matches to its target."""
        return self._impl.mf_metric(metric, threshold)

    def _axis(self, name):
        for axis, points, _, _ in self._impl.layout()["axes"]:
            if axis == name:
                return points
        return None

    @property
    def time(self):
        """The table's time levels [s]."""
        return self._axis("time")

    @property
    def x(self):
        """Cell centres along x [m]."""
        return self._axis("x")

    @property
    def y(self):
        """Cell centres along y [m] (the plane; None on the line)."""
        return self._axis("y")

    def to_xarray(self):
        """The table as an xarray Dataset with the policy file's variable, dimension and
        attribute names; its data are the table's own memory (no copy)."""
        import xarray as xr  # imported when first needed: it takes a second
        layout = self._impl.layout()
        coords = {name: xr.Variable((name,), points, attrs)
                  for name, points, _, attrs in layout["axes"]}
        data = {name: xr.Variable(tuple(dims), values, attrs)
                for name, dims, values, attrs in layout["arrays"] if values is not None}
        return xr.Dataset(data, coords=coords, attrs=layout["attributes"])

    def save(self, path, compression=None):
        """Writes the policy file `mfswarm solve` writes (atomically: nothing half-written);
        compression defaults to the config's output.compression. Returns the path."""
        self._impl.save(os.fspath(path), compression)
        return path

    def __repr__(self):
        r = self.report
        return (f"<mfswarm.Policy {self.source}: dims {self.dims}, {r['status']} in "
                f"{r['iterations']} iterations>")


def _policy_array(name):
    def get(self):
        return self._impl.array(name)
    get.__name__ = name
    get.__doc__ = f"The table's {name} (a read-only view of its memory), or None."
    return property(get)


for _name in _core.array_names():  # the layout's arrays (io/policy_file.hpp), by their names
    setattr(Policy, _name, _policy_array(_name))


def solve(config, threads=None, progress=None):
    """Solves the mean-field game for `config` (a Config, or what load_config takes), as
    `mfswarm solve`: the memory check first (MemoryLimitError), then the solve on `threads`
    threads (None: every core) with the GIL released. progress=True draws a bar. Raises
    SolverDiverged when the solver diverges, KeyboardInterrupt on Ctrl-C; warns (RuntimeWarning)
    when it does not converge."""
    c = as_config(config)
    with reporter("solve", progress) as report:
        return Policy(_core.solve(c._impl, threads, report))


def load_policy(path):
    """The policy of a policy file (`mfswarm solve`) or of a run file that embeds one
    (`mfswarm run`). OSError when it cannot be read, ConfigError when it is not a valid policy."""
    path = os.fspath(path)
    _check_readable(path)
    return Policy(_core.load_policy(path))


def as_policy(policy):
    """`policy` as a Policy: a Policy, a policy file's path, or None."""
    if policy is None or isinstance(policy, Policy):
        return policy
    return load_policy(policy)
