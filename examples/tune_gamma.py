#!/usr/bin/python3
"""Tunes the collision-aversion factor gamma with scipy.optimize so that the swarm's
time-averaged collision fraction meets a target, then checks it by flying the swarm.

The objective is the mean-field prediction of the metric (Policy.mf_metric), smooth in gamma,
so Brent's root finder (scipy.optimize.brentq) works on log10(gamma); each evaluation is one
solve. The found gamma is then flown (a Monte Carlo run) and, for comparison, found again by
mfswarm.tune (`mfswarm tune`), which runs the same kind of search in C++.

    PYTHONPATH=build/python /usr/bin/python3 examples/tune_gamma.py [--quick] [--target C]
"""
import argparse
import pathlib

from scipy.optimize import brentq

import mfswarm

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="configs/quick.yaml's small line")
    ap.add_argument("--target", type=float, default=None,
                    help="the time-averaged collision fraction to meet (default: 0.251 with "
                         "--quick, else 0.2)")
    args = ap.parse_args()
    if args.quick:
        base = mfswarm.load_config(ROOT / "configs" / "quick.yaml", {"costs.congestion": "gust"})
        target = 0.251 if args.target is None else args.target
    else:
        base = mfswarm.load_config(ROOT / "configs" / "paper_gust.yaml")
        target = 0.2 if args.target is None else args.target
    lo, hi = 0.0, 2.0  # log10(gamma): gamma from 1 to 100

    solved = {}

    def gap(log_gamma):
        config = mfswarm.load_config(base, {"mfg.gamma": 10.0 ** log_gamma})
        policy = mfswarm.solve(config)
        solved[log_gamma] = (config, policy)
        c = policy.mf_metric("time_avg_collision_fraction")
        print(f"  gamma = {10 ** log_gamma:9.4f}: mean-field collision fraction {c:.5f}")
        return c - target

    log_gamma = brentq(gap, lo, hi, xtol=1e-4)
    config, policy = solved.get(log_gamma) or (None, None)
    if policy is None:
        gap(log_gamma)
        config, policy = solved[log_gamma]
    gamma = 10.0 ** log_gamma
    run = mfswarm.simulate(config, policy, seed=1)
    c = run.summary["time_avg_collision_fraction"]
    n = config["geometry.num_uavs"]
    print(f"scipy.optimize.brentq: gamma = {gamma:.5g} gives the mean-field "
          f"{policy.mf_metric():.5f} (target {target}); flown: {c['mean']:.5f} +- {c['ci95']:.5f} "
          f"over {c['defined']} replications, against (N - 1)/N times the mean field "
          f"{(n - 1) / n * policy.mf_metric():.5f}")
    tuned = mfswarm.tune(base, "mfg.gamma", (1.0, 100.0), target, tolerance=1e-4)
    print(f"mfswarm.tune:          gamma = {tuned.attrs['value']:.5g} gives the mean-field "
          f"{tuned.attrs['mf_metric']:.5f} after {tuned.sizes['evaluation']} solves")


if __name__ == "__main__":
    main()
