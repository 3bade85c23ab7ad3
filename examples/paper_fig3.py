#!/usr/bin/python3
"""The paper's Fig. 3 from Python: the collision fraction over time for gamma = 0.1, 1 and 10
and the w_e = 0 baseline, each solved and then flown by N UAVs with one seed (solid: simulated,
with its 95% CI; dotted: the mean-field prediction). Under the `gust` coupling (configs/
paper_gust.yaml), where gamma matters: collisions fall sooner for a higher gamma.

    PYTHONPATH=build/python /usr/bin/python3 examples/paper_fig3.py [--quick] [-o fig3.png]

--quick runs configs/quick.yaml's small line with the same coupling (seconds instead of about a
minute and a half on two cores). scripts/figures.py draws the same figure from a sweep's file.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import mfswarm  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the small line of configs/quick.yaml")
    ap.add_argument("-o", "--output", default="fig3.png", help="the figure (PNG)")
    args = ap.parse_args()
    if args.quick:
        base = mfswarm.load_config(ROOT / "configs" / "quick.yaml",
                                   {"costs.congestion": "gust", "wind.model": "ou",
                                    "wind.theta": 10.0, "wind.sigma_u": 1.0})
    else:
        base = mfswarm.load_config(ROOT / "configs" / "paper_gust.yaml")

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    cases = [(f"gamma = {g:g}", {"mfg.gamma": g}) for g in (0.1, 1.0, 10.0)]
    cases.append(("baseline w_e = 0", {"costs.w_e": 0.0}))
    for label, overrides in cases:
        config = mfswarm.load_config(base, overrides)
        policy = mfswarm.solve(config)
        run = mfswarm.simulate(config, policy, seed=1)
        series = run.to_xarray()["/series/collision_fraction"]
        t, mean, ci = series.time.values, series["mean"].values, series["ci95"].values
        line, = ax.plot(t, mean, label=label)
        ax.fill_between(t, mean - ci, mean + ci, color=line.get_color(), alpha=0.2, linewidth=0)
        ax.plot(policy.time, policy.collision_fraction, ":", color=line.get_color())
        c = run.summary["time_avg_collision_fraction"]
        print(f"{label:18s} time-averaged collision fraction {c['mean']:.4f} +- {c['ci95']:.4f} "
              f"(mean field {policy.mf_metric():.4f})")
    ax.set_xlabel("time t [s]")
    ax.set_ylabel("collision fraction [-]")
    ax.set_ylim(bottom=0)
    ax.set_title(f"Fig. 3, gust coupling, N = {base['geometry.num_uavs']}", fontsize=9)
    ax.legend(fontsize=8)
    fig.savefig(args.output, dpi=130, bbox_inches="tight")
    print(f"-> {args.output}")


if __name__ == "__main__":
    main()
