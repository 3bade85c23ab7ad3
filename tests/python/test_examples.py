"""The examples of examples/ run, in their quick form, and draw what they say."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SOURCE

EXAMPLES = sorted((SOURCE / "examples").glob("*.py"))


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.stem)
def test_example_runs_quick(tmp, script):
    args = [sys.executable, str(script), "--quick"]
    draws = "-o" in script.read_text()
    if draws:
        args += ["-o", str(tmp / "figure.png")]
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp / ".matplotlib"))
    r = subprocess.run(args, cwd=tmp, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    if draws:
        assert (tmp / "figure.png").stat().st_size > 10000
    assert r.stdout.strip()


def test_there_are_the_three_examples():
    assert {p.stem for p in EXAMPLES} >= {"paper_fig3", "tune_gamma", "layout_policy"}
