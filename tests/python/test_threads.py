"""Solves and flights release the GIL: two solves in two Python threads give the serial results
bit for bit, and Python keeps running beside a solve."""
import threading

import numpy as np

import mfswarm
from conftest import QUICK


def test_two_solves_in_two_threads_equal_serial():
    configs = [mfswarm.load_config(QUICK, {"mfg.gamma": g}) for g in (1.0, 10.0)]
    serial = [mfswarm.solve(c, threads=1) for c in configs]
    results = [None, None]

    def work(i):
        results[i] = mfswarm.solve(configs[i], threads=1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s, r in zip(serial, results):
        assert r is not None
        for name in ("velocity", "density", "value", "collision_fraction"):
            assert np.array_equal(getattr(s, name), getattr(r, name)), name
    assert not np.array_equal(serial[0].velocity, serial[1].velocity)  # two different problems


def test_two_flights_in_two_threads_equal_serial():
    config = mfswarm.load_config(QUICK)
    policy = mfswarm.solve(config)
    serial = [mfswarm.simulate(config, policy, seed=s, threads=1).summary for s in (1, 2)]
    results = [None, None]

    def work(i):
        results[i] = mfswarm.simulate(config, policy, seed=i + 1, threads=1).summary

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    # repr: every float to its last bit, and a NaN (an undefined summary) equal to itself.
    assert repr(results) == repr(serial)
    assert repr(serial[0]) != repr(serial[1])  # another seed, another run


def test_python_runs_beside_a_solve():
    """While a solve runs in one thread, the main thread keeps executing Python: the GIL is
    released for the solve's whole length."""
    config = mfswarm.load_config(QUICK, {"time.horizon": 20.0})
    done = threading.Event()
    t = threading.Thread(target=lambda: (mfswarm.solve(config, threads=1), done.set()))
    t.start()
    spins = 0
    while not done.is_set():
        spins += 1
    t.join()
    # Had the solve held the GIL, the loop would not have run until the solve ended.
    assert spins > 100000
