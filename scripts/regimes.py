#!/usr/bin/env python3
"""The regime study: where can energy-aware mean-field flocking save energy per bit at equal
reliability? (docs/regimes.md)

    scripts/regimes.py MFSWARM OUTDIR [--quick] [--top K]

Stage 1 maps the drift baseline's saving ceiling over every cell of configs/study_regimes.yaml
(`mfswarm ceiling`: channel model x altitude x per-UAV bandwidth x user layout, from the channel
alone). Stage 2 flies the full study of configs/study_regimes_cell.yaml (the literal model and the
gust and collision couplings, each by the table and by `local` control, against its w_e = 0
baseline at the same setting and its matched baseline at equal mean-field reliability) in the
cells with the largest ceiling of each channel model (--top K: the K largest) and in two cells
for contrast: the paper's and the median one.
Re-running resumes: finished sweep points are kept.

Writes into OUTDIR:
  map.h5                          the ceiling map (kind "ceiling", docs/outputs.md)
  cells/<cell>/study.h5, ...      each studied cell's sweep, with scripts/figures.py's output
  regimes.md, regimes.csv         per studied cell: ceiling, savings with 95% CIs, collision level
  fig_regime_ceiling.{png,pdf}    the ceiling over altitude x bandwidth, a panel per model and layout
  fig_regime_saving.{png,pdf}     the matched savings of the studied cells on the same panels
  fig_regime_best_pareto.png, fig_regime_best_density.png   the best cell's Pareto front (with
                                  the floor) and density snapshots, copied from its folder
--quick: a 2 x 2 x 2 map and one cell of 20 UAVs over 10 s (the test command's check, ~1 min).
Needs numpy, h5py and matplotlib (Debian's /usr/bin/python3: scripts/setup.sh installs them).
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import figures  # noqa: E402  (first: it re-runs this script under a Python with the packages)

import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (figures.py chose the Agg backend)
import numpy as np  # noqa: E402

from sweep_points import text  # noqa: E402

MAP_CONFIG = os.path.join(ROOT, "configs", "study_regimes.yaml")
CELL_CONFIG = os.path.join(ROOT, "configs", "study_regimes_cell.yaml")
# The quick map: the same layouts over a smaller grid; the quick cell: a small, short swarm.
QUICK_AXES = ["--key", "channel.scenario", "--values", "umi_av,rma_av",
              "--key", "geometry.altitude", "--values", "25,300",
              "--key", "channel.bandwidth_per_uav_hz", "--values", "2e5,2e7"]
QUICK_CELL = ["geometry.num_uavs=20", "time.horizon=10", "sim.replications=4", "mfg.dx=1",
              "mfg.tolerance=1e-5", "sim.snapshot_every=20"]
PAPER_CELL = {"channel.scenario": "umi_av", "geometry.altitude": 300.0,
              "channel.bandwidth_per_uav_hz": 2e5, "variant": "disc"}
MODELS = ("literal", "gust", "collision")


def run(cmd):
    """Runs one step; a step that cannot start or fails ends the study with its exit code and what
    to do (mfswarm has printed its own error above)."""
    print("+ " + " ".join(cmd), flush=True)
    try:
        done = subprocess.run(cmd)
    except OSError as e:
        sys.exit(f"regimes.py: cannot run {cmd[0]}: {e.strerror}; give the mfswarm executable "
                 "(scripts/reproduce-paper --regimes builds it)")
    if done.returncode != 0:
        print(f"regimes.py: {os.path.basename(cmd[0])} {cmd[1]} failed (exit {done.returncode}); "
              "fix what it says and re-run: finished sweep points are kept", file=sys.stderr)
        sys.exit(done.returncode)


def read_map(path):
    """The cells of a ceiling map as dicts: name, variant, each axis, overrides, the columns."""
    with h5py.File(path, "r") as f:
        g = f["cells"]
        n = int(f.attrs["num_cells"])
        cols = {k: g[k][()] for k in g if k not in ("cell", "variant", "problem", "overrides")}
        cells = []
        for i in range(n):
            c = {"name": text(g["cell"][i]), "variant": text(g["variant"][i]),
                 "problem": text(g["problem"][i]), "overrides": text(g["overrides"][i]).splitlines()}
            for k, v in cols.items():
                c[k] = float(v[i]) if np.issubdtype(v.dtype, np.number) else text(v[i])
            cells.append(c)
    return cells


def label(c):
    """A short folder name: model-h<altitude>-B<bandwidth>-<layout>."""
    return (f"{c['channel.scenario']}-h{c['geometry.altitude']:g}-B{c['channel.bandwidth_per_uav_hz']:.0e}-"
            f"{c['variant']}").replace("+0", "").replace("+", "")


def is_cell(c, want):
    return all(c[k] == v for k, v in want.items())


def pick(cells, top):
    """The studied cells: the `top` largest ceilings of each channel model (largest first), then
    the paper's cell and the median cell for contrast."""
    ok = sorted([c for c in cells if not c["problem"]], key=lambda c: -c["saving_ceiling"])
    chosen = []
    for model in dict.fromkeys(c["channel.scenario"] for c in ok):
        chosen += [c for c in ok if c["channel.scenario"] == model][:top]
    chosen.sort(key=lambda c: -c["saving_ceiling"])
    for c in [c for c in ok if is_cell(c, PAPER_CELL)] + [ok[len(ok) // 2]]:
        if c not in chosen:
            chosen.append(c)
    return chosen


def study_cell(mfswarm, c, outdir, quick):
    folder = os.path.join(outdir, "cells", label(c))
    os.makedirs(folder, exist_ok=True)
    sets = list(c["overrides"])
    # rates in units of 5 B [bit/s] (1 Mbit/s at the paper's 200 kHz): the energy term weighs as
    # much against flocking at every bandwidth (docs/regimes.md)
    sets.append(f"costs.rate_unit={5 * c['channel.bandwidth_per_uav_hz']:g}")
    if quick:
        sets += QUICK_CELL
    cmd = [mfswarm, "sweep", "--config", CELL_CONFIG, "-o", os.path.join(folder, "study.h5"), "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    run(cmd)
    run(["/usr/bin/python3", os.path.join(HERE, "figures.py"), os.path.join(folder, "study.h5"), folder])
    return folder


def cell_rows(c, folder):
    """One row per model of a studied cell: the table's and local control's savings, from the
    cell's summary.csv (scripts/figures.py)."""
    with open(os.path.join(folder, "summary.csv")) as f:
        summary = [r for r in csv.DictReader(f) if r["baseline"] == "0"]
    rows = []
    for m in MODELS:
        table = [r for r in summary if r["model"] == m and r["control"] == "table"]
        local = [r for r in summary if r["model"] == m and r["control"] not in ("table", "cucker_smale")]
        if not table:
            continue
        t, lo = table[0], local[0] if local else None
        row = {"cell": label(c), "model": m, "channel.scenario": c["channel.scenario"],
               "geometry.altitude_m": c["geometry.altitude"],
               "channel.bandwidth_per_uav_hz": c["channel.bandwidth_per_uav_hz"], "layout": c["variant"],
               "ceiling_drift": c["saving_ceiling"]}
        for k in ("collision_time_avg", "collision_time_avg_ci95", "saving_same_setting",
                  "saving_same_setting_ci95", "ceiling_same_setting", "saving_matched",
                  "saving_matched_ci95", "ceiling_matched", "matched_collision_time_avg"):
            row[k] = float(t[k])
        # the whole-horizon energy per bit's savings (NaN from a summary.csv written before them)
        for k in ("saving_matched_horizon", "saving_matched_horizon_ci95", "ceiling_matched_horizon"):
            row[k] = float(t.get(k, "nan"))
        for k in ("saving_same_setting", "saving_same_setting_ci95", "saving_matched",
                  "saving_matched_ci95", "collision_time_avg"):
            row["local_" + k] = float(lo[k]) if lo else float("nan")
        rows.append(row)
    return rows


def write_atomically(path, text_):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text_)
    os.replace(tmp, path)


def tables(rows, outdir):
    cols = list(rows[0].keys())
    lines = [",".join(cols)] + [",".join(f"{r[k]:.6g}" if isinstance(r[k], float) else str(r[k]) for k in cols)
                                for r in rows]
    write_atomically(os.path.join(outdir, "regimes.csv"), "\n".join(lines) + "\n")
    pc = figures.percent
    md = ["| cell | model | drift ceiling | collision fraction | same-setting saving (ceiling) | "
          "matched saving (ceiling) | matched saving, whole horizon (ceiling) | local: matched saving |",
          "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['cell']} | {r['model']} | {pc(r['ceiling_drift'])} | "
                  f"{r['collision_time_avg']:.4f} ± {r['collision_time_avg_ci95']:.4f} | "
                  f"{pc(r['saving_same_setting'], r['saving_same_setting_ci95'])} ({pc(r['ceiling_same_setting'])}) | "
                  f"{pc(r['saving_matched'], r['saving_matched_ci95'])} ({pc(r['ceiling_matched'])}) | "
                  f"{pc(r['saving_matched_horizon'], r['saving_matched_horizon_ci95'])} "
                  f"({pc(r['ceiling_matched_horizon'])}) | "
                  f"{pc(r['local_saving_matched'], r['local_saving_matched_ci95'])} |")
    best = max((r for r in rows if np.isfinite(r["saving_matched"])), key=lambda r: r["saving_matched"], default=None)
    md.append("")
    if best is not None:
        md.append(f"Largest matched saving: {pc(best['saving_matched'], best['saving_matched_ci95'])} "
                  f"({best['model']} in {best['cell']}, ceiling {pc(best['ceiling_matched'])}).")
        md.append("A cell reaches 50% at equal reliability: "
                  + ("yes." if best["saving_matched"] >= 0.5 else "no."))
    horizon = max((r for r in rows if np.isfinite(r["saving_matched_horizon"])),
                  key=lambda r: r["saving_matched_horizon"], default=None)
    if horizon is not None:
        md.append("Largest matched saving of the whole-horizon energy per bit: "
                  f"{pc(horizon['saving_matched_horizon'], horizon['saving_matched_horizon_ci95'])} "
                  f"({horizon['model']} in {horizon['cell']}, ceiling {pc(horizon['ceiling_matched_horizon'])}).")
    md.append("Savings are 1 - E / E_baseline of the time-averaged swarm energy per bit, 95% CIs paired "
              "over replications; `same-setting` against the w_e = 0 baseline of the same coupling and "
              "gamma, `matched` against the w_e = 0 baseline tuned to the same mean-field time-averaged "
              "collision fraction; each ceiling is 1 - E_floor / E_baseline for that baseline; the drift "
              "ceiling is the channel-only one of the map (docs/model.md section 13). The whole-horizon "
              "column is the matched saving of sum_t sum_i e_i / sum_t sum_i R_i, the energy over the bits "
              "delivered, against the same baseline (docs/model.md, the energy per bit over a horizon).")
    write_atomically(os.path.join(outdir, "regimes.md"), "\n".join(md) + "\n")
    return best


def panels(cells, values_of, title, outdir, name, fmt="{:.1f}"):
    """A heat map per (model, layout): altitude across, bandwidth up; NaN cells blank."""
    models = list(dict.fromkeys(c["channel.scenario"] for c in cells))
    layouts = list(dict.fromkeys(c["variant"] for c in cells))
    hs = sorted({c["geometry.altitude"] for c in cells})
    bs = sorted({c["channel.bandwidth_per_uav_hz"] for c in cells})
    fig, axes = plt.subplots(len(layouts), len(models), figsize=(3.6 * len(models), 2.8 * len(layouts)),
                             squeeze=False, constrained_layout=True)
    vmax = max([v for c in cells for v in [values_of(c)] if np.isfinite(v)] + [1e-9])
    for i, lay in enumerate(layouts):
        for j, mod in enumerate(models):
            z = np.full((len(bs), len(hs)), np.nan)
            for c in cells:
                if c["variant"] == lay and c["channel.scenario"] == mod:
                    z[bs.index(c["channel.bandwidth_per_uav_hz"]), hs.index(c["geometry.altitude"])] = values_of(c)
            ax = axes[i][j]
            im = ax.imshow(z, origin="lower", aspect="auto", cmap="viridis", vmin=0, vmax=vmax)
            for (y, x), v in np.ndenumerate(z):
                if np.isfinite(v):
                    ax.text(x, y, fmt.format(v), ha="center", va="center", fontsize=6,
                            color="white" if v < 0.6 * vmax else "black")
            ax.set_xticks(range(len(hs)), [f"{h:g}" for h in hs], fontsize=7)
            ax.set_yticks(range(len(bs)), [f"{b / 1e6:g}" for b in bs], fontsize=7)
            ax.set_xlabel("altitude [m]", fontsize=7)
            ax.set_ylabel("bandwidth per UAV [MHz]", fontsize=7)
            ax.set_title(f"{mod}, {lay}", fontsize=8)
    fig.colorbar(im, ax=axes, shrink=0.6, label="[%]")
    fig.suptitle(title, fontsize=9)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(outdir, f"{name}.{ext}"), dpi=130)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mfswarm", help="the mfswarm executable")
    ap.add_argument("outdir")
    ap.add_argument("--quick", action="store_true", help="a small map and one small cell")
    ap.add_argument("--top", type=int, default=None, help="cells studied per channel model, by the largest ceiling (default 1)")
    args = ap.parse_args()
    top = args.top if args.top is not None else 1
    if top < 1:
        sys.exit("regimes.py: --top must be at least 1")
    try:
        os.makedirs(args.outdir, exist_ok=True)
    except OSError as e:
        sys.exit(f"regimes.py: cannot create the output folder {args.outdir}: {e.strerror}")
    map_path = os.path.join(args.outdir, "map.h5")
    run([args.mfswarm, "ceiling", "--config", MAP_CONFIG, "-o", map_path, "--quiet"]
        + (QUICK_AXES if args.quick else []))
    cells = read_map(map_path)
    ok = [c for c in cells if not c["problem"]]
    print(f"regimes.py: {len(cells)} cells, {len(cells) - len(ok)} outside their channel model; "
          f"drift ceilings {100 * min(c['saving_ceiling'] for c in ok):.2f}% .. "
          f"{100 * max(c['saving_ceiling'] for c in ok):.2f}%")
    chosen = pick(cells, top)[: 1 if args.quick else None]
    rows, folders = [], {}
    for c in chosen:
        folders[label(c)] = study_cell(args.mfswarm, c, args.outdir, args.quick)
        rows += cell_rows(c, folders[label(c)])
    best = tables(rows, args.outdir)
    panels(cells, lambda c: 100 * c["saving_ceiling"] if not c["problem"] else np.nan,
           "Drift ceiling 1 - E_floor / E_drift [%] (channel only; blank: outside the model)",
           args.outdir, "fig_regime_ceiling")
    by_cell = {}
    for r in rows:
        if np.isfinite(r["saving_matched"]):
            by_cell[r["cell"]] = max(by_cell.get(r["cell"], -np.inf), r["saving_matched"])
    panels(cells, lambda c: 100 * by_cell.get(label(c), np.nan),
           "Largest matched saving at equal reliability [%] of the studied cells (gust, collision)",
           args.outdir, "fig_regime_saving", "{:.2f}")
    if best is not None:
        for src, dst in (("fig5_pareto.png", "fig_regime_best_pareto.png"),
                         ("fig2_density.png", "fig_regime_best_density.png")):
            path = os.path.join(folders[best["cell"]], src)
            if os.path.exists(path):
                shutil.copyfile(path, os.path.join(args.outdir, dst))
    with open(os.path.join(args.outdir, "regimes.md")) as f:
        print(f.read(), end="")


if __name__ == "__main__":
    main()
