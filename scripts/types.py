#!/usr/bin/env python3
"""The user-type study's table (docs/types.md): configs/study_types.yaml flies K = 1, 2, 4, 8 types
under three airframes, the literal model against the w_e = 0 baseline at the same setting and the
`collision` coupling against the baseline matched to its mean-field collision fraction.

    scripts/types.py STUDY.h5 OUTDIR
        STUDY.h5: mfswarm sweep of configs/study_types.yaml

Writes OUTDIR/types.md (the table) and prints it. Savings are paired over replications (the same
random streams) with 95% CIs (scripts/figures.py's paired_saving); the ceiling is
1 - E_floor / E_baseline. Needs numpy and h5py (Debian's /usr/bin/python3).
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
FRAMES = ("paper", "light", "rotary")
KS = ("k1", "k2", "k4", "k8")


def pct(x, ci=None):
    if not np.isfinite(x):
        return "—"
    return f"{100 * x:.2f}%" if ci is None else f"{100 * x:.2f}% ± {100 * ci:.2f}"


def mf_collision(p):
    return float(np.nanmean(p.mf_collision)) if p.mf_collision is not None else float("nan")


def table(points):
    by = {p.variant: p for p in points}
    lines = ["| airframe | K | literal: energy per bit [J/bit] | literal: saving (same setting) | "
             "collision: MF collision (point / matched) | collision: saving at equal reliability | "
             "ceiling (floor) |", "| --- | --- | --- | --- | --- | --- | --- |"]
    for f in FRAMES:
        base = by.get(f + "_baseline")
        for k in KS:
            lit, col, mat = (by.get(f"{f}_{k}"), by.get(f"{f}_{k}_collision"),
                             by.get(f"{f}_{k}_collision_matched"))
            if lit is None:
                continue
            e, e_ci = lit.summaries[EPB][:2]
            same = figures.paired_saving(lit, base) if base is not None else (np.nan, np.nan)
            matched = figures.paired_saving(col, mat) if col is not None and mat is not None else (np.nan, np.nan)
            ceiling = (figures.ceiling(lit.energy_floor, *base.summaries[EPB][:2])[0]
                       if base is not None else np.nan)
            mc = f"{mf_collision(col):.4f} / {mf_collision(mat):.4f}" if col and mat else "—"
            lines.append(f"| {f} | {k[1:]} | {e:.5g} ± {e_ci:.2g} | {pct(*same)} | {mc} | "
                         f"{pct(*matched)} | {pct(ceiling)} |")
    return "\n".join(lines)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, outdir = sys.argv[1:]
    os.makedirs(outdir, exist_ok=True)
    points, _ = sp.load(path, sp.Point)
    text = ["# The user-type study", "",
            "configs/study_types.yaml: the wide layout (UMi-AV, 25 m, 20 MHz per UAV), gamma = 10, "
            "100 UAVs over 40 s, 30 replications; K = 1 is users.types: one.", "", table(points), ""]
    bad = [p.name for p in points if not p.converged]
    if bad:
        text += ["Not converged: " + ", ".join(bad), ""]
    with open(os.path.join(outdir, "types.md"), "w") as f:
        f.write("\n".join(text))
    print("\n".join(text))


if __name__ == "__main__":
    main()
