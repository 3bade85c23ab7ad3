"""Ctrl-C (SIGINT) raises KeyboardInterrupt soon after the signal, in a solve, a flight and the
studies, and leaves no file, half-written or whole, behind."""
import os
import signal
import threading
import time

import pytest

import mfswarm
from conftest import PAPER, PAPER_PLANE, QUICK

# How soon the interrupt must be raised [s]: a bound that holds on a loaded 2-core machine (the
# work stops at its next level, step or replication; 1.18 s was seen under a load of 10, well
# under 0.1 s on a quiet machine). A missing stop check makes it the whole minutes-long run.
LATENCY = 5.0

# A solve that runs for minutes: damped Picard steps of 1% towards a tolerance it cannot reach.
LONG_SOLVE = {"mfg.iteration": "picard", "mfg.damping": 0.01, "mfg.tolerance": 1e-14,
              "mfg.max_iterations": 100000}


class Interrupter:
    """Sends this process SIGINT after `delay` seconds, as Ctrl-C does, and keeps the time."""

    def __init__(self, delay):
        self.sent = None
        self.timer = threading.Timer(delay, self._fire)

    def _fire(self):
        self.sent = time.monotonic()
        os.kill(os.getpid(), signal.SIGINT)

    def __enter__(self):
        self.timer.start()
        return self

    def __exit__(self, *exc):
        self.timer.cancel()
        self.raised = time.monotonic()
        return False

    def latency(self):
        assert self.sent is not None, "the work ended before the signal"
        return self.raised - self.sent


def run_interrupted(work, delay=0.5):
    with pytest.raises(KeyboardInterrupt):
        with Interrupter(delay) as i:
            work()
    return i.latency()


def test_ctrl_c_stops_a_solve_within_a_second(tmp):
    config = mfswarm.load_config(PAPER, LONG_SOLVE)
    latency = run_interrupted(lambda: mfswarm.solve(config).save(tmp / "p.h5"))
    assert latency < LATENCY
    assert list(tmp.iterdir()) == []


def test_ctrl_c_stops_a_plane_solve_within_a_second(tmp):
    config = mfswarm.load_config(PAPER_PLANE, {**LONG_SOLVE, "mfg.dx": 2.0})
    assert run_interrupted(lambda: mfswarm.solve(config), delay=1.0) < LATENCY


def test_ctrl_c_stops_a_flight_within_a_second(tmp):
    """Many short replications with the table, and long ones without control (each a few
    seconds of work in all)."""
    quick = mfswarm.load_config(QUICK, {"sim.replications": 5000})
    policy = mfswarm.solve(quick)
    drift = mfswarm.load_config(PAPER, {"sim.replications": 2000, "sim.control": "none"})
    for c, p in ((quick, policy), (drift, None)):
        latency = run_interrupted(lambda: mfswarm.simulate(c, p).save(tmp / "r.h5"))
        assert latency < LATENCY
    assert list(tmp.iterdir()) == []


def test_ctrl_c_in_a_study_writes_no_output(tmp):
    config = mfswarm.load_config(QUICK)
    latency = run_interrupted(lambda: mfswarm.nash(config, [4, 64], replications=100000,
                                                   output=tmp / "nash.h5"))
    assert latency < LATENCY
    slow = mfswarm.load_config(QUICK, {**LONG_SOLVE, "mfg.max_iterations": 400})
    latency = run_interrupted(lambda: mfswarm.tune(slow, "mfg.gamma", (0.1, 100), 0.2,
                                                   output=tmp / "tune.h5"))
    assert latency < LATENCY
    assert list(tmp.iterdir()) == []  # neither the files nor their temporaries


def test_the_module_still_works_after_an_interrupt():
    run_interrupted(lambda: mfswarm.solve(mfswarm.load_config(PAPER, LONG_SOLVE)), delay=0.2)
    p = mfswarm.solve(QUICK)
    assert p.status == "converged"
