#!/usr/bin/env python3
"""The user-type study's table (docs/types.md): configs/study_types.yaml flies K = 1, 2, 4, 8 types
of the wide layout under four airframe settings, each against its w_e = 0 baseline at the same
setting.

    scripts/types.py STUDY.h5 OUTDIR
        STUDY.h5: mfswarm sweep of configs/study_types.yaml

Writes OUTDIR/types.md (the table) and prints it. Savings are paired over replications (the same
random streams) with 95% CIs (scripts/figures.py's paired_saving): against the baseline, and
against K = 1 (what knowing the user adds); the ceiling is 1 - E_floor / E_baseline. Needs numpy
and h5py (Debian's /usr/bin/python3).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import figures  # noqa: E402  (first: it re-runs this script under a Python with the packages)

import numpy as np  # noqa: E402

import sweep_points as sp  # noqa: E402

EPB = "time_avg_energy_per_bit"
COLL = "time_avg_collision_fraction"
FRAMES = ("paper", "light", "light_weak", "rotary")
KS = ("k1", "k2", "k4", "k8")


def pct(x, ci=None):
    if not np.isfinite(x):
        return "—"
    return f"{100 * x:.2f}%" if ci is None else f"{100 * x:.2f}% ± {100 * ci:.2f}"


def table(points):
    by = {p.variant: p for p in points}
    lines = ["| airframe | K | energy per bit [J/bit] | collision fraction | saving against the "
             "baseline (same setting) | saving against K = 1 | ceiling (floor) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for f in FRAMES:
        base, one = by.get(f + "_baseline"), by.get(f + "_k1")
        for k in KS:
            p = by.get(f"{f}_{k}")
            if p is None:
                continue
            e, e_ci = p.summaries[EPB][:2]
            c, c_ci = p.summaries[COLL][:2]
            same = figures.paired_saving(p, base) if base is not None else (np.nan, np.nan)
            typed = figures.paired_saving(p, one) if one is not None and k != "k1" else (np.nan, np.nan)
            ceiling = (figures.ceiling(p.energy_floor, *base.summaries[EPB][:2])[0]
                       if base is not None else np.nan)
            lines.append(f"| {f} | {k[1:]} | {e:.5g} ± {e_ci:.2g} | {c:.4f} ± {c_ci:.4f} | "
                         f"{pct(*same)} | {pct(*typed)} | {pct(ceiling)} |")
    return "\n".join(lines)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, outdir = sys.argv[1:]
    os.makedirs(outdir, exist_ok=True)
    points, _ = sp.load(path, sp.Point)
    text = ["# The user-type study", "",
            "configs/study_types.yaml: the wide layout (UMi-AV, 25 m, 20 MHz per UAV), gamma = 10, "
            "100 UAVs over 40 s, 30 replications, 1 m and 0.1 s cells; K = 1 is users.types: one.", "", table(points), ""]
    bad = [p.name for p in points if not p.converged]
    if bad:
        text += ["Not converged: " + ", ".join(bad), ""]
    with open(os.path.join(outdir, "types.md"), "w") as f:
        f.write("\n".join(text))
    print("\n".join(text))


if __name__ == "__main__":
    main()
