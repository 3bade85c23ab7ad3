"""mfswarm from Python: the mean-field game of Kim, Park, Bennis and Kim, and finite swarms
flown with its policy, on the same C++ library as the `mfswarm` command (docs/python.md).

    import mfswarm
    config = mfswarm.load_config("configs/quick.yaml", {"mfg.gamma": 10})
    policy = mfswarm.solve(config)                # `mfswarm solve`
    run = mfswarm.simulate(config, policy, seed=7)  # `mfswarm simulate`
    run.summary["time_avg_collision_fraction"]    # mean and 95% CI
"""
from . import channel
from ._core import __version__
from .config import Config, config_yaml, load_config
from .errors import (ConfigError, FileError, MemoryLimitError, Problem, SolverDiverged,
                     TargetUnreachable)
from .files import open
from .policy import Policy, load_policy, solve
from .run import Run, simulate
from .studies import ceiling, nash, tune

__all__ = ["Config", "ConfigError", "FileError", "MemoryLimitError", "Policy", "Problem", "Run",
           "SolverDiverged", "TargetUnreachable", "__version__", "ceiling", "channel",
           "config_yaml", "load_config", "load_policy", "nash", "open", "simulate", "solve",
           "tune"]
