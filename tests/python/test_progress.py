"""progress=: a callable receives the numbers of the running work; progress=True draws a tqdm
bar (in a terminal here; tqdm.auto draws a widget in a notebook)."""
import os
import pty
import subprocess
import sys

import mfswarm
from conftest import QUICK


def test_a_callable_hears_the_solve_and_the_flight():
    seen = []
    config = mfswarm.load_config(QUICK, {"sim.replications": 40})
    policy = mfswarm.solve(config, progress=seen.append)
    iterations = [d["iteration"] for d in seen]
    assert iterations == sorted(iterations) and iterations[-1] == policy.report["iterations"]
    assert seen[-1]["max_iterations"] == 100 and "residual_velocity" in seen[-1]
    flight = []
    mfswarm.simulate(config, policy, progress=flight.append)
    last = flight[-1]
    assert last["replications_done"] == last["replications_total"] == 40
    assert last["steps_done"] == last["steps_total"] and last["num_uavs"] == 20


def test_progress_true_draws_a_bar_in_a_terminal():
    """A child Python on a pseudo-terminal: tqdm writes its bar to stderr."""
    code = ("import mfswarm\n"
            f"c = mfswarm.load_config({QUICK!r}, {{'sim.replications': 400}})\n"
            "p = mfswarm.solve(c, progress=True)\n"
            "mfswarm.simulate(c, p, progress=True)\n")
    leader, follower = pty.openpty()
    child = subprocess.Popen([sys.executable, "-c", code], stdin=follower, stdout=follower,
                             stderr=follower, env=os.environ)
    os.close(follower)
    out = b""
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # the child closed the terminal
            break
        if not chunk:
            break
        out += chunk
    assert child.wait() == 0, out.decode(errors="replace")
    text = out.decode(errors="replace")
    assert "solve" in text and "simulate" in text and "iteration" in text, text
    assert "100%" in text or "400/400" in text or "rep 400/400" in text, text
