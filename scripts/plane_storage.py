#!/usr/bin/env python3
"""Does the stored plane policy fly like the solver's full-resolution table?

    scripts/plane_storage.py OUTDIR [--config configs/paper_plane_gust.yaml] [--set KEY=VALUE ...]
                             [--mfswarm build/release/mfswarm]

Runs `mfswarm run --keep-policy OUTDIR/policy.h5 -o OUTDIR/full.h5` (the swarm flies the solver's
table in memory, at full resolution and in double precision) and `mfswarm simulate --policy
OUTDIR/policy.h5 -o OUTDIR/stored.h5` (it flies the table as the policy file stores it: float32, on
every k-th time level), with the same config and seed. Prints the policy file's size and storage,
and the time-averaged collision fraction of both runs with its 95% CI; exits 1 when the stored
table's lies outside the full table's CI.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures as F  # noqa: E402,F401  (re-executes with Debian's python3 when packages are missing)

import argparse  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("--config", default="configs/paper_plane_gust.yaml")
    ap.add_argument("--set", action="append", default=[], help="config override, as for mfswarm")
    ap.add_argument("--mfswarm", default="build/release/mfswarm")
    a = ap.parse_args()
    os.makedirs(a.outdir, exist_ok=True)
    common = ["--config", a.config, "--quiet"] + [x for kv in a.set for x in ("--set", kv)]
    pol, full, stored = (os.path.join(a.outdir, n) for n in ("policy.h5", "full.h5", "stored.h5"))
    subprocess.run([a.mfswarm, "run", *common, "--keep-policy", pol, "-o", full], check=True)
    subprocess.run([a.mfswarm, "simulate", *common, "--policy", pol, "-o", stored], check=True)
    with h5py.File(pol, "r") as f:
        stride, dt = int(f.attrs["time_stride"]), float(f.attrs["solver_time_step"])
        prec = "float%d" % (8 * f["velocity"].dtype.itemsize)
    print(f"policy file {pol}: {os.path.getsize(pol) / 1e6:.1f} MB, {prec}, one in {stride} time levels "
          f"({stride * dt:g} s of the solver's {dt:g} s)")
    res = {}
    for name, path in (("full", full), ("stored", stored)):
        with h5py.File(path, "r") as f:
            s = f["summaries/time_avg_collision_fraction"]
            c = f["series/collision_fraction"]
            res[name] = (float(s.attrs["mean"]), float(s.attrs["ci95"]), c["mean"][()], c["ci95"][()])
        print(f"{name:>6}: time-averaged collision fraction {res[name][0]:.5f} +- {res[name][1]:.5f}")
    (mf, cf, sf, cif), (ms, _, ss, _) = res["full"], res["stored"]
    ok = np.isfinite(cif) & (cif > 0)
    worst = float(np.max(np.abs(ss - sf)[ok] / cif[ok])) if ok.any() else float("nan")
    within = abs(ms - mf) <= cf
    print(f"difference {ms - mf:+.2e} ({'within' if within else 'OUTSIDE'} the full table's 95% CI); "
          f"largest pointwise |c_stored - c_full| = {worst:.2f} CI")
    sys.exit(0 if within else 1)


if __name__ == "__main__":
    main()
