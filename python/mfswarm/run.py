"""Runs: simulate() (`mfswarm simulate`) and the Run it returns."""
import os

from . import _core
from .config import Config, as_config
from .files import open_image
from .immutable import Immutable
from .policy import as_policy
from .progress import reporter


class Run(Immutable):
    """A finished Monte Carlo run: `summary` (the time-averaged metrics with their 95% CIs, as
    `mfswarm simulate` prints them), `counters`, to_xarray() (the run file's groups) and save()
    (the run file)."""
    __slots__ = ()

    @property
    def summary(self):
        """{name: {"mean", "ci95", "defined", "replications", "units", "description"}}; a
        summary defined in no replication has defined = 0 (its mean is not a number then)."""
        return self._impl.summary

    @property
    def counters(self):
        """Event counts summed over the replications: out_of_table, reflections, ..."""
        return self._impl.counters

    @property
    def config(self):
        return Config(self._impl.config)

    @property
    def warning(self):
        """The policy's fit warning (another N or per-UAV bandwidth), or ""."""
        return self._impl.warning

    replications = property(lambda self: self._impl.replications)
    num_uavs = property(lambda self: self._impl.num_uavs)
    dims = property(lambda self: self._impl.dims)
    seed = property(lambda self: self._impl.seed)
    seconds = property(lambda self: self._impl.seconds, doc="wall time of the run [s]")
    collision_engine = property(lambda self: self._impl.collision_engine)

    def to_xarray(self):
        """The run file's groups, as mfswarm.open() gives a file (a DataTree, or a dict of
        Datasets keyed by group path: "/", "/series/collision_fraction", ...)."""
        return open_image(self._impl.image())

    def save(self, path):
        """Writes the run file `mfswarm simulate` writes (atomically). Returns the path."""
        self._impl.save(os.fspath(path))
        return path

    def __repr__(self):
        return (f"<mfswarm.Run {self.replications} replications of {self.num_uavs} UAVs, "
                f"{self.seconds:.2f} s>")


def simulate(config, policy=None, replications=None, seed=None, threads=None, progress=None):
    """Flies config's swarm with `policy` (a Policy or a policy file; None only with
    sim.control none or cucker_smale), as `mfswarm simulate`: the policy's fit and the memory are
    checked first, then sim.replications replications (or `replications`) with sim.seed (or
    `seed`) fly on `threads` threads (None: every core) with the GIL released. The same config
    and seed give the CLI's numbers bit for bit, for any thread count."""
    c = as_config(config)
    overrides = {}
    if replications is not None:
        overrides["sim.replications"] = replications
    if seed is not None:
        overrides["sim.seed"] = seed
    if overrides:
        c = c.with_overrides(overrides)
    p = as_policy(policy)
    with reporter("simulate", progress) as report:
        return Run(_core.simulate(c._impl, None if p is None else p._impl, threads, report))
