#!/usr/bin/env python3
"""The ε-Nash gap of the policy table at finite N (docs/model.md, "The ε-Nash gap of the table at
finite N"; docs/nash.md): `mfswarm nash` per model, then a table and the figure.

    scripts/nash.py OUTDIR [--models gust,collision] [--sizes 10,100,1000,10000]
                    [--uav-runs 1000000] [--plane] [--quick] [--mfswarm PATH]

Per model it solves one policy (configs/paper_<model>.yaml, or paper_plane_<model>.yaml with
--plane) and runs `mfswarm nash` over the sizes with ceil(uav-runs / N) replications each (at
least 2), so that every size flies about the same number of UAV-runs. --quick runs the pipeline
on configs/quick.yaml's line in seconds (the ctest Nash.Quick). Writes to OUTDIR:
  nash_<model>.h5        the nash files;
  nash.md                per model and N: the mean-field gap, the Monte Carlo gain with its CI,
                         the cost of flying the table, both fits of ε(N) ~ a N^slope;
  fig_nash.{png,pdf}     ε(N) on log-log axes: the mean-field gap, the Monte Carlo gain with its
                         CI (sizes where it is resolved), the floor at N -> infinity, and the fitted
                         slopes.
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402,F401  (re-executes with Debian's python3 when packages are missing)

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        sys.exit(f"nash: {' '.join(cmd)} exited {done.returncode}:\n{done.stderr}")


def config_of(model, plane, quick):
    if quick:
        return os.path.join(ROOT, "configs", "quick.yaml"), [
            "--set", f"costs.congestion={model}", "--set", "mfg.dx=1", "--set", "mfg.dt=0.1"] + (
            ["--set", "wind.model=ou", "--set", "wind.theta=10", "--set", "wind.sigma_u=1"]
            if model == "gust" else ["--set", "costs.w_c=3"])
    name = f"paper_plane_{model}.yaml" if plane else f"paper_{model}.yaml"
    return os.path.join(ROOT, "configs", name), []


def read(path):
    with h5py.File(path, "r") as f:
        d = {k: f[k][()] for k in ("size", "gap_mf", "gain", "gain_ci95", "cost_table_mf",
                                   "cost_conform", "cost_conform_ci95", "replications",
                                   "deviators", "max_velocity_change")}
        d.update({k: float(f.attrs[k]) for k in f.attrs if k.startswith(("fit_", "gap_floor"))})
    return d


def fit_text(d, which):
    if d[f"fit_{which}_points"] < 2:
        return "fewer than 2 resolved sizes"
    return (f"{d[f'fit_{which}_slope']:.3f} ± {d[f'fit_{which}_slope_ci95']:.3f} "
            f"over {int(d[f'fit_{which}_points'])} sizes")


def table(results):
    lines = ["| model | N | replications × deviators | J(table), mean field [cost·s] | "
             "J(table), agents [cost·s] | gap, mean field [cost·s] | gain, agents [cost·s] | "
             "max \\|v_BR − v\\| [m/s] |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for model, d in results.items():
        for i, n in enumerate(d["size"]):
            lines.append(
                f"| {model} | {n} | {d['replications'][i]} × {d['deviators'][i]} | "
                f"{d['cost_table_mf'][i]:.5f} | {d['cost_conform'][i]:.4f} ± "
                f"{d['cost_conform_ci95'][i]:.4f} | {d['gap_mf'][i]:.3g} | "
                f"{d['gain'][i]:.3g} ± {d['gain_ci95'][i]:.2g} | "
                f"{d['max_velocity_change'][i]:.3g} |")
    lines.append("")
    for model, d in results.items():
        lines.append(f"- `{model}`: floor (N → ∞) {d['gap_floor_mf']:.3g} cost·s; ε(N) ~ N^slope: "
                     f"mean-field gap {fit_text(d, 'mf')}; agents' gain {fit_text(d, 'mc')}.")
    return "\n".join(lines) + "\n"


def figure(results, out):
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for (model, d), colour in zip(results.items(), ("C0", "C1", "C2")):
        n = d["size"].astype(float)
        gap = d["gap_mf"]
        ok = gap > 0
        label = f"{model}: mean-field gap"
        if d["fit_mf_points"] >= 2:
            label += f", slope {d['fit_mf_slope']:.2f} ± {d['fit_mf_slope_ci95']:.2f}"
        ax.loglog(n[ok], gap[ok], "o-", color=colour, label=label)
        res = (d["gain"] > d["gain_ci95"]) & (d["gain"] > 0)
        if res.any():
            g, c = d["gain"][res], d["gain_ci95"][res]
            label = f"{model}: agents' gain (95% CI)"
            if d["fit_mc_points"] >= 2:
                label += f", slope {d['fit_mc_slope']:.2f} ± {d['fit_mc_slope_ci95']:.2f}"
            ax.errorbar(n[res], g, yerr=[np.minimum(c, 0.999 * g), c], fmt="s", color=colour,
                        mfc="none", capsize=3, label=label)
        if d["gap_floor_mf"] > 0:
            ax.axhline(d["gap_floor_mf"], color=colour, ls=":", lw=1)
    if results:
        n = np.array([min(d["size"]) for d in results.values()] +
                     [max(d["size"]) for d in results.values()], dtype=float)
        first = next(iter(results.values()))
        if (first["gap_mf"] > 0).any():
            ref = first["gap_mf"][first["gap_mf"] > 0][0] * first["size"][first["gap_mf"] > 0][0] ** 2
            x = np.array([n.min(), n.max()])
            ax.loglog(x, ref * x ** -2.0, "k--", lw=0.8, label="N$^{-2}$")
    ax.set_xlabel("swarm size N")
    ax.set_ylabel("ε(N): one UAV's gain by deviating [cost·s]")
    ax.set_title("The table's ε-Nash gap at finite N")
    ax.legend(fontsize=7)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(out, f"fig_nash.{ext}"), dpi=150)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--models", default="gust,collision")
    ap.add_argument("--sizes", default=None)
    ap.add_argument("--uav-runs", type=int, default=None)
    ap.add_argument("--plane", action="store_true")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--mfswarm", default=os.path.join(ROOT, "build", "release", "mfswarm"))
    ap.add_argument("--threads", default="0")
    a = ap.parse_args()
    sizes = a.sizes or ("2,4,8,16,32" if a.quick else "10,100,1000,10000")
    uav_runs = a.uav_runs or (4000 if a.quick else 1000000)
    os.makedirs(a.outdir, exist_ok=True)
    results = {}
    for model in a.models.split(","):
        config, extra = config_of(model, a.plane, a.quick)
        out = os.path.join(a.outdir, f"nash_{model}.h5")
        run([a.mfswarm, "nash", "--config", config, "--sizes", sizes, "--uav-runs", str(uav_runs),
             "--threads", a.threads, "-q", "-o", out] + extra)
        results[model] = read(out)
    with open(os.path.join(a.outdir, "nash.md"), "w") as f:
        f.write(table(results))
    figure(results, a.outdir)
    print(f"nash: {', '.join(results)} -> {a.outdir}/nash.md, fig_nash.png")


if __name__ == "__main__":
    main()
