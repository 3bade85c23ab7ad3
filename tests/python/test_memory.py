"""The CLI's memory check in Python: work that cannot fit is refused with MemoryLimitError (a
MemoryError) naming the keys that would make it fit, before any work: no progress, no memory."""
import resource

import pytest

import mfswarm
from conftest import PAPER_PLANE, QUICK, cli, sets

# The paper's plane on 0.5 m cells over 2000 s: hundreds of GB.
HUGE_SOLVE = {"mfg.dx": 0.5, "time.horizon": 2000.0}
# A million replications with a position snapshot at every step: tens of GB.
HUGE_FLIGHT = {"sim.replications": 1000000, "sim.snapshot_every": 1}


def test_a_solve_that_cannot_fit_is_refused_before_any_work():
    config = mfswarm.load_config(PAPER_PLANE, HUGE_SOLVE)
    calls = []
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with pytest.raises(mfswarm.MemoryLimitError) as e:
        mfswarm.solve(config, progress=calls.append)
    grown = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before  # [kB]
    assert isinstance(e.value, MemoryError) and e.value.key == "memory"
    text = str(e.value)
    for part in ("estimated peak", "mfg.dx", "time.horizon", "nothing was started"):
        assert part in text
    assert calls == []           # the solve never started
    assert grown < 200 * 1024    # nothing near the estimate was allocated
    # The CLI refuses the same work with exit code 2 and the same reasons.
    r = cli("solve", "--config", PAPER_PLANE, *sets(HUGE_SOLVE), "-o", "/tmp/never.h5", check=False)
    assert r.returncode == 2 and "memory: the estimated peak" in r.stderr


def test_a_flight_that_cannot_fit_is_refused_before_any_work():
    config = mfswarm.load_config(QUICK)
    policy = mfswarm.solve(config)
    calls = []
    with pytest.raises(MemoryError) as e:
        mfswarm.simulate(config.with_overrides(HUGE_FLIGHT), policy, progress=calls.append)
    assert "sim.replications" in str(e.value) and "sim.snapshot_every" in str(e.value)
    assert calls == []
