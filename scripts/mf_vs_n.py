#!/usr/bin/env python3
"""The mean field against the finite swarm: simulated collision fraction minus (N - 1)/N times the
mean-field prediction, over N, at a fixed number of UAV-runs per N (docs/model.md, "Mean field
against N").

    scripts/mf_vs_n.py OUTDIR [--sizes 25,100,400,1600,6400] [--uav-runs 400000]
                       [--models gust,collision] [--plane | --plane-only] [--mfswarm PATH]

Per model it solves one policy (per-UAV bandwidth, so the table does not depend on N), then flies
it at every N with R = uav-runs / N replications and a seed of its own per N (independent samples:
the Philox streams of one seed are nested across N, so a shared seed would repeat one fluctuation
at every N). Writes to OUTDIR:
  mf_vs_n.csv   one row per model, geometry and N: the time-averaged simulated collision fraction
                and its 95% CI, (N - 1)/N x the MF time average, their difference, and the standard
                deviation of one swarm's time-averaged collision fraction with its 95% CI;
  mf_vs_n.md    that table, the pooled difference (the discretisation floor) with its CI and the
                chi-square test of an N-independent difference, the fit of |difference| to
                c N^-1/2 + floor, and the fitted slope of the per-swarm deviation against N;
  fig_mf_vs_n.{png,pdf}  the difference with its CI against N, and the per-swarm deviation on
                log-log axes with its fitted slope.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402,F401  (re-executes with Debian's python3 when packages are missing)

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIGS = {("gust", 1): "paper_gust.yaml", ("collision", 1): "paper_collision.yaml",
           ("gust", 2): "paper_plane_gust.yaml", ("collision", 2): "paper_plane_collision.yaml"}


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"mf_vs_n: {' '.join(cmd)} exited {done.returncode}:\n{done.stderr}")


def measure(mfswarm, config, policy, n, reps, seed, workdir, extra):
    out = os.path.join(workdir, f"run_{n}.h5")
    run([mfswarm, "simulate", "--config", config, "--policy", policy, "-q", "-o", out,
         "--seed", str(seed), "--set", f"geometry.num_uavs={n}",
         "--set", f"sim.replications={reps}", "--set", "output.per_replication=false"] + extra)
    with h5py.File(out, "r") as f:
        per_rep = f["summaries/time_avg_collision_fraction"][()]
        mf_series = f["collision_fraction_mf"][()]
        sim_series = f["series/collision_fraction/mean"][()]
    os.remove(out)
    # The summaries' time average and the series' time average weigh the samples alike; check it
    # so that the MF average below is taken the same way.
    if abs(per_rep.mean() - sim_series.mean()) > 1e-9 * max(1.0, abs(sim_series.mean())):
        sys.exit("mf_vs_n: the time average of the summaries differs from that of the series")
    mf = (n - 1) / n * mf_series.mean()
    sd = per_rep.std(ddof=1)
    half = stats.t.ppf(0.975, reps - 1) * sd / np.sqrt(reps)
    # 95% CI of a normal sample's standard deviation (chi-square).
    lo = sd * np.sqrt((reps - 1) / stats.chi2.ppf(0.975, reps - 1))
    hi = sd * np.sqrt((reps - 1) / stats.chi2.ppf(0.025, reps - 1))
    return dict(N=n, R=reps, sim=per_rep.mean(), sim_ci95=half, mf=mf, diff=per_rep.mean() - mf,
                swarm_std=sd, swarm_std_lo=lo, swarm_std_hi=hi)


def pooled(rows):
    d = np.array([r["diff"] for r in rows])
    se = np.array([r["sim_ci95"] for r in rows]) / 1.96
    w = 1.0 / se**2
    mean = (w * d).sum() / w.sum()
    chi2 = (w * (d - mean) ** 2).sum()
    return mean, 1.96 / np.sqrt(w.sum()), chi2, stats.chi2.sf(chi2, len(rows) - 1)


def fit_sqrt_law(rows):
    """Weighted least squares of |diff| = c N^-1/2 + floor; returns (c, c_ci, floor, floor_ci)."""
    n = np.array([r["N"] for r in rows], float)
    y = np.abs([r["diff"] for r in rows])
    se = np.array([r["sim_ci95"] for r in rows]) / 1.96
    a = np.column_stack([n**-0.5, np.ones_like(n)]) / se[:, None]
    coef, *_ = np.linalg.lstsq(a, y / se, rcond=None)
    cov = np.linalg.inv(a.T @ a)
    return coef[0], 1.96 * np.sqrt(cov[0, 0]), coef[1], 1.96 * np.sqrt(cov[1, 1])


def fit_slope(rows):
    """Slope of log(swarm_std) against log N, weighted by the std's standard error, with 95% CI."""
    n = np.log([r["N"] for r in rows])
    y = np.log([r["swarm_std"] for r in rows])
    se = np.array([1.0 / np.sqrt(2.0 * (r["R"] - 1)) for r in rows])  # of log(sd)
    a = np.column_stack([n, np.ones_like(n)]) / se[:, None]
    coef, *_ = np.linalg.lstsq(a, y / se, rcond=None)
    cov = np.linalg.inv(a.T @ a)
    return coef[0], 1.96 * np.sqrt(cov[0, 0]), coef[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--sizes", default="25,100,400,1600,6400")
    ap.add_argument("--uav-runs", type=int, default=400000)
    ap.add_argument("--models", default="gust,collision")
    ap.add_argument("--plane", action="store_true", help="also the plane (paper_plane_*.yaml)")
    ap.add_argument("--plane-only", action="store_true", help="the plane alone")
    ap.add_argument("--mfswarm", default=os.path.join(ROOT, "build/release/mfswarm"))
    ap.add_argument("--set", action="append", default=[], help="extra KEY=VALUE for every run")
    args = ap.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    if any(n < 2 for n in sizes):
        sys.exit("mf_vs_n: every size in --sizes must be at least 2")
    os.makedirs(args.outdir, exist_ok=True)
    extra = ["--set", "channel.bandwidth_mode=per_uav"]
    for kv in args.set:
        extra += ["--set", kv]
    table = []
    with tempfile.TemporaryDirectory(dir=args.outdir) as work:
        for dims in [2] if args.plane_only else [1, 2] if args.plane else [1]:
            for model in args.models.split(","):
                config = os.path.join(ROOT, "configs", CONFIGS[(model, dims)])
                policy = os.path.join(work, f"{model}_{dims}.h5")
                run([args.mfswarm, "solve", "--config", config, "-q", "-o", policy] + extra)
                for j, n in enumerate(sizes):
                    reps = max(2, args.uav_runs // n)
                    row = measure(args.mfswarm, config, policy, n, reps, 1000 + j, work, extra)
                    row.update(model=model, geometry="line" if dims == 1 else "plane")
                    print(f"{row['geometry']} {model} N={n} R={reps}: diff {row['diff']:+.5f} "
                          f"± {row['sim_ci95']:.5f}, swarm std {row['swarm_std']:.5f}", flush=True)
                    table.append(row)
    keys = ["model", "geometry", "N", "R", "sim", "sim_ci95", "mf", "diff", "swarm_std",
            "swarm_std_lo", "swarm_std_hi"]
    with open(os.path.join(args.outdir, "mf_vs_n.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(table)
    groups = sorted({(r["geometry"], r["model"]) for r in table})
    lines = ["# Mean field against N", "",
             f"Collision fraction, time-averaged over [0, T]; {args.uav_runs} UAV-runs per N; "
             "one seed per N.", "",
             "| geometry | model | N | R | simulated | (N − 1)/N · MF | difference | "
             "one swarm's std |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in table:
        lines.append(f"| {r['geometry']} | {r['model']} | {r['N']} | {r['R']} | {r['sim']:.5f} ± "
                     f"{r['sim_ci95']:.5f} | {r['mf']:.5f} | {r['diff']:+.5f} | "
                     f"{r['swarm_std']:.5f} [{r['swarm_std_lo']:.5f}, {r['swarm_std_hi']:.5f}] |")
    lines += ["", "| geometry | model | pooled difference (floor) | χ² of a constant (p) | "
              "fit c N^−1/2 + floor: c, floor | slope of one swarm's std |",
              "| --- | --- | --- | --- | --- | --- |"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4), constrained_layout=True)
    for k, g in enumerate(groups):
        rows = [r for r in table if (r["geometry"], r["model"]) == g]
        mean, ci, chi2, p = pooled(rows)
        c, cci, fl, flci = fit_sqrt_law(rows) if len(rows) > 2 else (np.nan,) * 4
        slope, sci, icept = fit_slope(rows) if len(rows) > 1 else (np.nan,) * 3
        lines.append(f"| {g[0]} | {g[1]} | {mean:+.5f} ± {ci:.5f} | {chi2:.1f} ({p:.2f}) | "
                     f"{c:+.4f} ± {cci:.4f}, {fl:+.5f} ± {flci:.5f} | {slope:.3f} ± {sci:.3f} |")
        n = np.array([r["N"] for r in rows], float)
        a.errorbar(n * (1 + 0.03 * k), [r["diff"] for r in rows], [r["sim_ci95"] for r in rows],
                   fmt="o-", capsize=3, color=f"C{k}", label=f"{g[0]}, {g[1]}")
        a.axhspan(mean - ci, mean + ci, color=f"C{k}", alpha=0.15)
        sd = np.array([r["swarm_std"] for r in rows])
        err = [sd - [r["swarm_std_lo"] for r in rows], [r["swarm_std_hi"] for r in rows] - sd]
        b.errorbar(n, sd, err, fmt="o", capsize=3, color=f"C{k}",
                   label=f"{g[0]}, {g[1]}: slope {slope:.3f} ± {sci:.3f}")
        b.plot(n, np.exp(icept) * n**slope, "-", color=f"C{k}", lw=1)
    a.axhline(0.0, color="grey", lw=0.8)
    a.set_xscale("log")
    a.set_xlabel("N [-]")
    a.set_ylabel("simulated − (N − 1)/N · MF [-]")
    a.set_title("time-averaged collision fraction (95% CI; band: pooled)", fontsize=9)
    a.legend(fontsize=8)
    b.set_xscale("log")
    b.set_yscale("log")
    b.set_xlabel("N [-]")
    b.set_ylabel("std of one swarm's time-averaged c [-]")
    b.set_title("one finite swarm against the mean field (95% CI)", fontsize=9)
    b.legend(fontsize=8)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(args.outdir, f"fig_mf_vs_n.{ext}"), dpi=130)
    with open(os.path.join(args.outdir, "mf_vs_n.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
